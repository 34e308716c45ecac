// The flat, validated, GPU-ready form of a scene: the std430 arrays of glsl/shared/scene_layout.h
// (one buffer per attribute), the textures packed into one RGBA8 (sRGB) texture array, and the
// statistics `eyesim scene-info` reports. Built by bvh::buildGpuScene (engine/bvh/build.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "glsl/shared/scene_layout.h"

namespace eyesim::bvh {

// All textures in layers of one size (bvh/texture_pack.h): texture i is layer i, copied to the
// layer origin (or resampled down when larger than the layer); Material::uvTransform maps into
// it. Layers are stored bottom row first (OpenGL's texture origin), so uv (0, 0) is the image's
// bottom-left corner; texels outside a texture's rectangle repeat it
// periodically (so mip levels never blend in padding). Empty
// (0 × 0 × 0) when the scene has no textures.
struct TextureArray {
    int width = 0;
    int height = 0;
    int layers = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4 * layers, sRGB-encoded colour, linear alpha
};

struct BvhStats {
    std::size_t nodes = 0;
    std::size_t leaves = 0;
    int depth = 0;
    double sahCost = 0.0;   // expected cost, traversal step = 1, triangle test = 1, relative to the root area (bvh/bvh_stats.h)
    double buildMs = 0.0;
    std::size_t maxLeafTriangles = 0;
};

struct GpuScene {
    std::vector<gpu::BvhNode> nodes;        // node 0 is the root
    std::vector<gpu::TriVerts> triVerts;    // in BVH leaf order
    std::vector<gpu::TriNormals> triNormals;
    std::vector<gpu::TriUVs> triUVs;
    std::vector<gpu::TriInfo> triInfo;
    std::vector<gpu::Material> materials;
    std::vector<gpu::Light> lights;
    gpu::SceneGlobals globals{};
    TextureArray textures;
    BvhStats stats;
};

} // namespace eyesim::bvh
