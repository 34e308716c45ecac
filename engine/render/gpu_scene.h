// The flat, validated, GPU-ready form of a scene: the BVH with its triangles in leaf order
// (bvh/triangle_bvh.h), the shading attributes in the same order, materials and lights in their
// std430 form (glsl/shared/scene_layout.h, one buffer per attribute), the textures packed into one
// RGBA8 (sRGB) texture array, and the statistics `eyesim scene-info` reports. GpuSceneBuffers
// (render/gpu_scene_buffers.h) uploads it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bvh/triangle_bvh.h"
#include "io/image_read.h"
#include "glsl/shared/scene_layout.h"
#include "scene/scene.h"

namespace eyesim::render {

// All textures in layers of one size (render/texture_pack.h): texture i is layer i, copied to the
// layer origin (or resampled down when larger than the layer); Material::uvTransform maps into
// it. Layers are stored bottom row first (OpenGL's texture origin), so uv (0, 0) is the image's
// bottom-left corner; texels outside a texture's rectangle repeat it periodically (so mip levels
// never blend in padding). Empty (0 × 0 × 0) when the scene has no textures.
struct TextureArray {
    int width = 0;
    int height = 0;
    int layers = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4 * layers, sRGB-encoded colour, linear alpha
};

struct GpuScene {
    bvh::TriangleBvh bvh;                    // nodes and vertices, leaf order
    // bvh.nodes collapsed to four-wide nodes with quantised boxes (bvh/four_wide.h): what the
    // closest-hit traversal reads.
    std::vector<gpu::BvhQuantNode> wideNodes;
    std::vector<gpu::TriNormals> triNormals; // the same order as bvh.triVerts
    std::vector<gpu::TriUVs> triUVs;
    std::vector<gpu::TriInfo> triInfo;
    std::vector<gpu::Material> materials;
    std::vector<gpu::Light> lights;
    gpu::SceneGlobals globals{};
    TextureArray textures;
    // Triangles of the scene left out because they have no area (scene::hasZeroArea): no ray can
    // hit them. `eyesim scene-info` reports the count.
    std::size_t degenerateTriangles = 0;
};

// Input limits: larger scenes are refused with InputError before anything large is allocated.
inline constexpr std::size_t kMaxTriangles = std::size_t{1} << 26;  // 67M: 3.2 GB of vertices, past any SSBO
inline constexpr double kMaxCoordinateM = 1.0e6;                    // |x|, |y|, |z| of any vertex, metres
inline constexpr int kMaxTextureDimension = 16384;                  // per scene texture side, texels
inline constexpr int kMaxRectLightSamples = 1024;

struct GpuSceneOptions {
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
    bvh::BvhBuilder builder = bvh::BvhBuilder::EmbreeMedium;
    bvh::BuilderSettings settings{};
    // Texture array layers: the largest scene texture, each side clamped to this many texels;
    // smaller textures sit at the layer origin (Material::uvTransform scales into them), larger
    // ones are resampled down to fit (OpenImageIO, in linear light). The image reader already
    // downsamples files to this size while reading them (io::kMaxTextureSidePx), so a larger
    // value would gain nothing for files.
    int maxTextureSize = io::kMaxTextureSidePx;
    // Upper bound on the whole texture array; the layer size is halved until it fits.
    std::size_t maxTextureBytes = std::size_t{512} << 20;
};

// Checks every index and number of `scene`, builds the BVH, stores the triangles in leaf order,
// converts materials and lights to their std430 form, packs textures, and validates the result
// (validateGpuScene). Zero-area triangles are dropped and counted. Throws InputError naming the
// scene, the mesh/material/light/texture and the offending value on any bad input, and when the
// BVH builder fails on the scene's triangles.
[[nodiscard]] GpuScene buildGpuScene(const scene::Scene& scene, const GpuSceneOptions& options = {});

// The check before anything is uploaded: the BVH (bvh::validateTriangleBvh), one attribute entry
// per triangle, every material index and texture layer against the array sizes, finite values,
// known flags and light types. Throws InputError naming the array, element, field, value and
// valid range, e.g. "GPU scene: triInfo[12].material: 40 is out of range (3 materials)".
void validateGpuScene(const GpuScene& scene);

} // namespace eyesim::render
