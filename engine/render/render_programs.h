// What every renderer in one GL context shares: the compiled programs of the three passes
// (G-buffer raster, trace compute, colour fullscreen), the exact sRGB decode table they read and
// an empty vertex array for attribute-less draws. Compiled once per context (a session holds one
// and hands it to each renderer), so a batch of jobs pays for shader compilation once.
#pragma once

#include "gl/objects.h"
#include "gl/shader.h"

namespace eyesim::render {

struct RenderPrograms {
    // Compiles and links the programs (a GL 4.5 context must be current); throws
    // std::runtime_error with the driver's log on a shader error. `traceDefines` are extra
    // #defines for trace.comp: shader variants for A/B measurements (bench/trace_variants.cpp).
    explicit RenderPrograms(const gl::Defines& traceDefines = {});

    gl::Program gbuffer;     // gbuffer.vert + gbuffer.frag
    gl::Program trace;       // trace.comp
    gl::Program colour;      // fullscreen.vert + colour.frag
    gl::Buffer srgbTable;    // 256 floats, std140 vec4[64], at ES_BINDING_SRGB_TABLE
    gl::VertexArray emptyVao;
};

} // namespace eyesim::render
