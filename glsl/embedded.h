// The shader sources under glsl/, embedded into the binary at build time (cmake/embed_files.py).
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace eyesim::glsl {

// The text of glsl/<path> (e.g. "shared/scene_layout.h", "trace.comp"), or nullopt.
std::optional<std::string_view> embeddedFile(std::string_view path);

// Every embedded path, so a test can compile every shader.
std::span<const std::string_view> embeddedPaths();

} // namespace eyesim::glsl
