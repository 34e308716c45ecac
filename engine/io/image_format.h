// Which of OpenImageIO's decoders may read an image, recognised from its bytes.
//
// Each image is opened by the plugin of its own format alone: OpenImageIO on its own hands an
// image that plugin cannot open to every other plugin it has (FFmpeg, DICOM, OpenVDB, camera
// raw, ...), each one more decoder an untrusted file would reach.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace eyesim::io {

// OpenImageIO's plugin ("png", "jpeg", "bmp", "tiff", "openexr") for the image whose first bytes
// are `head`, from its magic number; empty for any other format. Images held in memory (glTF
// buffers, data URIs) may be these formats.
[[nodiscard]] std::string_view imagePluginByMagic(std::span<const std::uint8_t> head);
inline constexpr const char* kMemoryImageFormats = "PNG, JPEG, BMP, TIFF and OpenEXR are supported";

// The plugin for an image file: imagePluginByMagic of its first bytes, else "hdr" for Radiance
// HDR (magic "#?"), else "targa" for a name ending ".tga" (TGA has no magic number); empty for any
// other file, or one that cannot be read.
[[nodiscard]] std::string_view imagePluginForFile(const std::filesystem::path& path);
inline constexpr const char* kFileImageFormats =
    "PNG, JPEG, BMP, TIFF, OpenEXR, Radiance HDR and TGA (.tga) are supported";

} // namespace eyesim::io
