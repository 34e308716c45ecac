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
    // Builder choice, measured with bench/bvh_build_bench.cpp in one run (Release, the shared
    // 2-core dev machine at load ≈ 13, so ±20 %; medians of 3; sphere clouds over a floor;
    // CPU = process CPU time of all threads; Ct = Ci = 1, leaves ≤ 8):
    //   triangles  builder          build CPU ms  SAH cost  CPU-trace Mrays/s (65k pinhole rays)
    //   8,978      binned-sah             5.7      4.088      15.9–16.1
    //              embree (rtcBuildBVH)   5.7      4.092      10.4–16.7
    //              median-split           1.5     19.57        3.4
    //   96,002     binned-sah            80        7.157       5.5
    //              embree                60–66     7.160       5.6–7.7
    //              median-split          22       25.23        3.1
    //   980,002    binned-sah          1441       12.509       3.5
    //              embree               807–888   12.506       2.9–3.4
    //              median-split         288       37.85        1.4
    //   reference: Embree's own scene BVH (rtcNewScene + rtcCommitScene), build CPU ms:
    //   medium 2.4 / 29 / 776, high (spatial splits) 17 / 153 / 1456.
    // The two SAH builders give the same tree quality (SAH within 0.1 %, trace speed within the
    // noise); Embree builds large scenes 1.2–1.8× faster, and its output is deterministic
    // (tests/bvh Builders.AreDeterministic), so it is the default. RTC_BUILD_QUALITY_HIGH gives
    // the identical tree without a split callback (one slot per triangle), so medium it is.
    BvhBuilder builder = BvhBuilder::EmbreeMedium;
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
