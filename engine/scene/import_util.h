// Small helpers the scene importers share: bounded whole-file reads and URI decoding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace eyesim::scene {

inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{64} << 20; // JSON scene
inline constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{2} << 30;  // glTF/GLB/OBJ/bin

// The whole file; throws InputError "FILE: no such file" / "cannot read" / "is N bytes, over the
// limit of M" before allocating.
[[nodiscard]] std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& file, std::uintmax_t maxBytes);
[[nodiscard]] std::string readFileText(const std::filesystem::path& file, std::uintmax_t maxBytes);

// Throws InputError "FILE: no such file" unless `file` is an existing regular file.
void requireRegularFile(const std::filesystem::path& file);

// RFC 3986 percent-decoding ("my%20chart.png" → "my chart.png"); malformed escapes stay as is.
[[nodiscard]] std::string percentDecode(std::string_view uri);

// Lower-cased extension including the dot (".glb").
[[nodiscard]] std::string lowerExtension(const std::filesystem::path& file);

} // namespace eyesim::scene
