// Shader programs from the files under glsl/ (embedded at build time). An #include resolver
// splices `#include "path"` (relative to the including file, else to glsl/) and emits
// `#line N K` so compile errors name the right file and line; the log maps K back to a path.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gl/objects.h"

namespace eyesim::gl {

struct ShaderStage {
    GLenum type;           // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::string path;      // relative to glsl/, e.g. "trace.comp"
};

// `#define NAME VALUE` lines inserted after #version.
using Defines = std::vector<std::pair<std::string, std::string>>;

// Resolves includes and defines; the returned source starts with "#version 450 core".
// Throws std::runtime_error naming the file and line of a missing include or include cycle.
std::string assembleShaderSource(std::string_view path, const Defines& defines = {});

// Compiles and links; throws std::runtime_error with the driver's log, file names restored.
Program buildProgram(const std::vector<ShaderStage>& stages, const Defines& defines = {});

} // namespace eyesim::gl
