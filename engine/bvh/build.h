// Scene → GpuScene: checks every index and number of the scene, builds the BVH, stores the
// triangles in leaf order, converts materials and lights to their std430 form, packs textures.
#pragma once

#include <cstddef>

#include "bvh/builder.h"
#include "bvh/gpu_scene.h"
#include "scene/scene.h"

namespace eyesim::bvh {

// Input limits: larger scenes are refused with InputError before anything large is allocated.
inline constexpr std::size_t kMaxTriangles = std::size_t{1} << 26;  // 67M: 3.2 GB of vertices, past any SSBO
inline constexpr double kMaxCoordinateM = 1.0e6;                    // |x|, |y|, |z| of any vertex, metres
inline constexpr int kMaxTextureDimension = 16384;                  // per scene texture side, texels
inline constexpr int kMaxRectLightSamples = 1024;

struct BuildOptions {
    // Builder choice, measured with bench/bvh_build_bench.cpp (2 shared cores, Release,
    // procedural sphere-cloud scenes; SAH cost as in bvh_stats.h, build ms median of the runs):
    //   see the table in docs/bvh.md. The binned SAH is within a few per cent of Embree's
    //   full-sweep SAH cost and is the faster of the two, so it is the default.
    BvhBuilder builder = BvhBuilder::BinnedSah;
    BuilderSettings settings{};
    // Texture array layers: the largest scene texture, each side clamped to this many texels;
    // smaller textures sit at the layer origin (Material::uvTransform scales into them), larger
    // ones are resampled down to fit (OpenImageIO, in linear light).
    int maxTextureSize = 4096;
    // Upper bound on the whole texture array; the layer size is halved until it fits.
    std::size_t maxTextureBytes = std::size_t{512} << 20;
};

// Builds the GPU form of `scene` and validates it (validateGpuScene). Throws InputError naming
// the scene, the mesh/material/light/texture and the offending value on any bad input.
GpuScene buildGpuScene(const scene::Scene& scene, const BuildOptions& options = {});

} // namespace eyesim::bvh
