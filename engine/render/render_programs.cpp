#include "render/render_programs.h"

#include <array>
#include <cmath>

#include "gl/shader.h"
#include "gl/state.h"

namespace eyesim::render {
namespace {

// IEC 61966-2-1 decode of every 8-bit code, in double precision.
std::array<float, 256> srgbDecodeTable() {
    std::array<float, 256> table{};
    for (int i = 0; i < 256; ++i) {
        const double c = i / 255.0;
        table[static_cast<std::size_t>(i)] =
            static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return table;
}

} // namespace

RenderPrograms::RenderPrograms(const gl::Defines& traceDefines)
    : gbuffer(gl::buildProgram({{GL_VERTEX_SHADER, "gbuffer.vert"}, {GL_FRAGMENT_SHADER, "gbuffer.frag"}})),
      trace(gl::buildProgram({{GL_COMPUTE_SHADER, "trace.comp"}}, traceDefines)),
      colour(gl::buildProgram({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "colour.frag"}})),
      emptyVao(gl::makeVertexArray()) {
    const std::array<float, 256> table = srgbDecodeTable();
    srgbTable = gl::makeBuffer(sizeof(table), table.data());
    gl::checkErrors("shader set-up");
}

} // namespace eyesim::render
