// buildGpuScene: input checks, leaf-order triangles, attributes, materials, lights, textures,
// byte sizes and the budget check.
#include <algorithm>
#include <cmath>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "render/gpu_scene.h"
#include "render/gpu_bytes.h"
#include "core/error.h"
#include "test_scenes.h"

namespace eyesim::bvh {
namespace {

using render::buildGpuScene;
using render::GpuScene;
using render::GpuSceneOptions;
using render::GpuBuffer;
using render::gpuBytes;
using render::checkGpuBudget;
using render::gpuBytes;
using render::gpuBytesTotal;

using ::testing::HasSubstr;

void expectInputError(const scene::Scene& s, const std::string& fragment, const GpuSceneOptions& o = {}) {
    try {
        (void)buildGpuScene(s, o);
        ADD_FAILURE() << "accepted a scene that should fail with '" << fragment << "'";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
}

scene::Mesh quad() {
    scene::Mesh m;
    m.name = "quad";
    m.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

TEST(BuildInput, RejectsIndexOutOfRange) {
    scene::Scene s = test::sceneWithMeshes({quad(), quad()});
    s.meshes[1].indices[4] = 912;
    expectInputError(s, "test: meshes[1] 'quad'.indices[4]: 912 is out of range (mesh has 4 vertices)");
}

TEST(BuildInput, RejectsNonFiniteAndHugeVertices) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    s.meshes[0].positions[2].y = std::numeric_limits<float>::quiet_NaN();
    expectInputError(s, "meshes[0] 'quad'.positions[2]");
    s.meshes[0].positions[2].y = 3e7f;
    expectInputError(s, "within ±1e6 m");
}

TEST(BuildInput, RejectsBadMaterialTextureAndAttributeCounts) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    s.meshes[0].material = 1;
    expectInputError(s, "meshes[0] 'quad'.material: 1 is out of range (scene has 1 materials)");
    s = test::sceneWithMeshes({quad()});
    s.materials[0].texture = 0;
    expectInputError(s, "materials[0].texture: 0 is out of range (scene has 0 textures; -1 = none)");
    s = test::sceneWithMeshes({quad()});
    s.meshes[0].indices.pop_back();
    expectInputError(s, "5 indices is not a multiple of 3");
    s = test::sceneWithMeshes({quad()});
    s.meshes[0].normals.resize(3, glm::vec3(0, 0, 1));
    expectInputError(s, ".normals: 3 normals for 4 positions");
    s = test::sceneWithMeshes({quad()});
    s.textures.push_back(scene::Texture{"img.png", 4, 4, std::vector<std::uint8_t>(10)});
    expectInputError(s, "textures[0] 'img.png': holds 10 bytes, 4×4 RGBA8 needs 64");
    s = test::sceneWithMeshes({quad()});
    s.materials[0].ior = std::numeric_limits<float>::infinity();
    expectInputError(s, "materials[0].ior: inf is outside 1–5");
}

TEST(BuildInput, RejectsBadLights) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    scene::Light spot;
    spot.kind = scene::LightKind::Spot;
    spot.innerConeDeg = 40.0f;
    spot.outerConeDeg = 30.0f;
    s.lights = {spot};
    expectInputError(s, "lights[0].innerConeDeg: 40 is outside 0–30");
    scene::Light rect;
    rect.kind = scene::LightKind::Rect;
    rect.edgeU = glm::vec3(1, 0, 0);
    rect.edgeV = glm::vec3(2, 0, 0);
    s.lights = {rect};
    expectInputError(s, "span no area");
    scene::Light dir;
    dir.kind = scene::LightKind::Directional;
    dir.direction = glm::vec3(0.0f);
    s.lights = {dir};
    expectInputError(s, "lights[0].direction: (0, 0, 0) must be a finite non-zero vector");
}

TEST(Build, TrianglesAreAPermutationInLeafOrder) {
    scene::Scene s = test::sceneWithMeshes({test::triangleSoup(3000, 0.05f, 61), test::icosphere(0.3f, 2)});
    const GpuScene g = buildGpuScene(s);
    ASSERT_EQ(g.bvh.triVerts.size(), 3000u + 320u);
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (std::size_t i = 0; i < g.bvh.triVerts.size(); ++i) {
        const gpu::TriInfo& info = g.triInfo[i];
        ASSERT_LT(info.mesh, s.meshes.size());
        EXPECT_TRUE(seen.insert({info.mesh, info.primitive}).second) << "triangle stored twice";
        const scene::Mesh& m = s.meshes[info.mesh];
        EXPECT_EQ(glm::vec3(g.bvh.triVerts[i].v0), m.positions[m.indices[3 * info.primitive]]);
        EXPECT_EQ(glm::vec3(g.bvh.triVerts[i].v2), m.positions[m.indices[3 * info.primitive + 2]]);
        EXPECT_EQ(g.bvh.triVerts[i].v1.w, 1.0f);
    }
    // Every leaf slot is covered by exactly one leaf.
    std::vector<int> covered(g.bvh.triVerts.size(), 0);
    for (const gpu::BvhNode& n : g.bvh.nodes) {
        for (std::uint32_t k = 0; k < n.leftCount; ++k) ++covered[n.left + k];
        for (std::uint32_t k = 0; k < n.rightCount; ++k) ++covered[n.right + k];
    }
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    EXPECT_EQ(g.bvh.stats.nodes, g.bvh.nodes.size());
    EXPECT_EQ(g.globals.counts, glm::uvec4(g.bvh.nodes.size(), g.bvh.triVerts.size(), 1, 0));
}

TEST(Build, NormalsAndUvsFromTheMeshOrTheFace) {
    scene::Mesh withAttributes = quad();
    withAttributes.normals = {{0, 0, 2}, {0, 0, 2}, {0, 3, 4}, {0, 0, 2}};
    withAttributes.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    scene::Mesh bare = quad(); // counter-clockwise in the xy plane: face normal +z
    const GpuScene g = buildGpuScene(test::sceneWithMeshes({withAttributes, bare}));
    for (std::size_t i = 0; i < g.triInfo.size(); ++i) {
        const gpu::TriInfo& info = g.triInfo[i];
        if (info.mesh == 1) {
            EXPECT_EQ(glm::vec3(g.triNormals[i].n0), glm::vec3(0, 0, 1));
            EXPECT_EQ(g.triUVs[i].uv01, glm::vec4(0.0f));
        } else if (info.primitive == 0) {
            // Triangle (0, 1, 2): given normals normalised; (0, 3, 4) → (0, 0.6, 0.8).
            EXPECT_EQ(glm::vec3(g.triNormals[i].n0), glm::vec3(0, 0, 1));
            EXPECT_NEAR(g.triNormals[i].n2.y, 0.6f, 1e-6f);
            EXPECT_NEAR(g.triNormals[i].n2.z, 0.8f, 1e-6f);
            EXPECT_EQ(g.triNormals[i].n2.w, 0.0f);
            EXPECT_EQ(g.triUVs[i].uv01, glm::vec4(0, 0, 1, 0));
            EXPECT_EQ(g.triUVs[i].uv2, glm::vec4(1, 1, 0, 0));
        }
    }
}

TEST(Build, MaterialsAndLights) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    s.materials.resize(4);
    s.materials[1].kind = scene::MaterialKind::Unlit;
    s.materials[1].emission = glm::vec3(0.2f, 0.4f, 0.6f);
    s.materials[1].twoSided = false;
    s.materials[2].kind = scene::MaterialKind::Mirror;
    s.materials[2].reflectance = glm::vec3(0.9f);
    s.materials[3].kind = scene::MaterialKind::Dielectric;
    s.materials[3].ior = 1.333f;
    scene::Light spot;
    spot.kind = scene::LightKind::Spot;
    spot.position = glm::vec3(1, 2, 3);
    spot.direction = glm::vec3(0, -2, 0);
    spot.innerConeDeg = 30.0f;
    spot.outerConeDeg = 60.0f;
    spot.color = glm::vec3(1.0f, 0.5f, 0.25f);
    spot.intensity = 4.0f;
    scene::Light rect;
    rect.kind = scene::LightKind::Rect;
    rect.position = glm::vec3(-0.5f, 2.9f, -0.5f);
    rect.edgeU = glm::vec3(1, 0, 0);
    rect.edgeV = glm::vec3(0, 0, 1);
    rect.direction = glm::vec3(0, -1, 0);
    rect.samples = 9;
    s.lights = {spot, rect};
    const GpuScene g = buildGpuScene(s);

    EXPECT_EQ(g.materials[0].flags, ES_MATERIAL_TWO_SIDED);
    EXPECT_EQ(g.materials[0].textureLayer, ES_NO_TEXTURE);
    EXPECT_EQ(g.materials[1].flags, ES_MATERIAL_UNLIT);
    EXPECT_EQ(g.materials[1].emission, glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(g.materials[2].flags, ES_MATERIAL_MIRROR | ES_MATERIAL_TWO_SIDED);
    EXPECT_EQ(g.materials[2].reflectance, glm::vec3(0.9f));
    EXPECT_EQ(g.materials[3].flags, ES_MATERIAL_DIELECTRIC | ES_MATERIAL_TWO_SIDED);
    EXPECT_FLOAT_EQ(g.materials[3].ior, 1.333f);

    const gpu::Light& gs = g.lights[0];
    EXPECT_EQ(gs.type, ES_LIGHT_SPOT);
    EXPECT_EQ(gs.direction, glm::vec3(0, -1, 0));
    EXPECT_NEAR(gs.cosInner, std::sqrt(3.0f) / 2.0f, 1e-6f); // cos 30°
    EXPECT_NEAR(gs.cosOuter, 0.5f, 1e-6f);                   // cos 60°
    EXPECT_EQ(gs.intensity, glm::vec3(4.0f, 2.0f, 1.0f));
    const gpu::Light& gr = g.lights[1];
    EXPECT_EQ(gr.type, ES_LIGHT_RECT);
    EXPECT_EQ(gr.edgeU, glm::vec3(1, 0, 0));
    EXPECT_EQ(gr.samples, 9u);
    EXPECT_EQ(g.globals.counts.z, 4u);
    EXPECT_EQ(g.globals.counts.w, 2u);
    EXPECT_EQ(glm::vec3(g.globals.skyTop), s.background.top);
}

TEST(Build, TexturesShareOneLayerSizeWithUvScaleAndGlRowOrder) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    // 4 × 2 texture: row 0 (top) red, row 1 (bottom) blue; and an 8 × 8 grey one.
    scene::Texture small{"small", 4, 2, {}};
    for (int i = 0; i < 4; ++i) small.rgba.insert(small.rgba.end(), {255, 0, 0, 255});
    for (int i = 0; i < 4; ++i) small.rgba.insert(small.rgba.end(), {0, 0, 255, 255});
    s.textures = {small, scene::Texture{"grey", 8, 8, std::vector<std::uint8_t>(256, 128)}};
    s.materials.resize(2);
    s.materials[0].texture = 0;
    s.materials[1].texture = 1;
    const GpuScene g = buildGpuScene(s);
    EXPECT_EQ(g.textures.width, 8);
    EXPECT_EQ(g.textures.height, 8);
    EXPECT_EQ(g.textures.layers, 2);
    EXPECT_EQ(g.materials[0].uvTransform, glm::vec4(0.5f, 0.25f, 0.0f, 0.0f));
    EXPECT_EQ(g.materials[1].uvTransform, glm::vec4(1.0f, 1.0f, 0.0f, 0.0f));
    EXPECT_EQ(g.materials[1].textureLayer, 1u);
    // Layer row 0 is the image's bottom row (blue), row 1 its top row (red); the rest of the layer
    // repeats the texture, so mip levels of the small texture average blue and red only.
    auto texel = [&](int layer, int x, int y) {
        return &g.textures.rgba[((static_cast<std::size_t>(layer) * 8 + static_cast<std::size_t>(y)) * 8 +
                                 static_cast<std::size_t>(x)) * 4];
    };
    EXPECT_EQ(texel(0, 0, 0)[2], 255);
    EXPECT_EQ(texel(0, 3, 1)[0], 255);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const bool blueRow = y % 2 == 0;
            EXPECT_EQ(texel(0, x, y)[0], blueRow ? 0 : 255) << x << "," << y;
            EXPECT_EQ(texel(0, x, y)[2], blueRow ? 255 : 0) << x << "," << y;
            EXPECT_EQ(texel(0, x, y)[3], 255) << x << "," << y;
        }
    EXPECT_EQ(texel(1, 7, 7)[0], 128);
}

TEST(Build, OversizedTexturesAreResampledInLinearLight) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    // A black/white checker of single texels, 16 × 16, into a 4-texel layer: each output texel
    // averages equal black and white, linear 0.5, which sRGB-encodes to 188 (not 128).
    scene::Texture checker{"checker", 16, 16, {}};
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const std::uint8_t v = ((x + y) % 2) ? 255 : 0;
            checker.rgba.insert(checker.rgba.end(), {v, v, v, 255});
        }
    s.textures = {checker};
    s.materials[0].texture = 0;
    GpuSceneOptions o;
    o.maxTextureSize = 4;
    const GpuScene g = buildGpuScene(s, o);
    ASSERT_EQ(g.textures.width, 4);
    ASSERT_EQ(g.textures.height, 4);
    EXPECT_EQ(g.materials[0].uvTransform, glm::vec4(1.0f, 1.0f, 0.0f, 0.0f));
    for (std::size_t i = 0; i < 16; ++i) {
        EXPECT_NEAR(g.textures.rgba[4 * i], 188, 3) << "texel " << i;
        EXPECT_EQ(g.textures.rgba[4 * i + 3], 255);
    }
}

TEST(Build, TextureArrayIsShrunkToItsByteBudget) {
    scene::Scene s = test::sceneWithMeshes({quad()});
    s.textures = {scene::Texture{"a", 64, 64, std::vector<std::uint8_t>(64 * 64 * 4, 200)},
                  scene::Texture{"b", 64, 64, std::vector<std::uint8_t>(64 * 64 * 4, 100)}};
    GpuSceneOptions o;
    o.maxTextureBytes = 2 * 32 * 32 * 4; // room for two 32 × 32 layers
    const GpuScene g = buildGpuScene(s, o);
    EXPECT_EQ(g.textures.width, 32);
    EXPECT_EQ(g.textures.height, 32);
    EXPECT_LE(g.textures.rgba.size(), o.maxTextureBytes);
    EXPECT_NEAR(g.textures.rgba[0], 200, 1); // a uniform texture stays uniform when resampled
}

TEST(GpuBytes, PerBufferSizesFollowTheLayout) {
    const GpuScene g = buildGpuScene(test::sceneWithMeshes({test::triangleSoup(1000, 0.05f, 62)}));
    const std::vector<GpuBuffer> buffers = gpuBytes(g);
    auto bytesOf = [&](std::string_view name) {
        for (const GpuBuffer& b : buffers)
            if (b.name == name) return b.bytes;
        return std::size_t{0};
    };
    EXPECT_EQ(bytesOf("bvh_nodes"), 64 * g.bvh.nodes.size());
    EXPECT_EQ(bytesOf("tri_verts"), 48u * 1000);
    EXPECT_EQ(bytesOf("tri_normals"), 48u * 1000);
    EXPECT_EQ(bytesOf("tri_uvs"), 32u * 1000);
    EXPECT_EQ(bytesOf("tri_info"), 16u * 1000);
    EXPECT_EQ(bytesOf("materials"), 80u);
    EXPECT_EQ(bytesOf("scene_globals"), 64u);
    // Four-wide nodes, boxes quantised: 64 bytes each (half the two-wide nodes they replace).
    EXPECT_EQ(bytesOf("bvh_wide_nodes"), 64 * g.wideNodes.size());
    EXPECT_LT(g.wideNodes.size(), g.bvh.nodes.size());
    EXPECT_EQ(gpuBytesTotal(g), 64 * g.bvh.nodes.size() + 64 * g.wideNodes.size() + 144u * 1000 + 80 + 64);
}

TEST(GpuBytes, BudgetCheckTripsForASmallLimit) {
    const GpuScene g = buildGpuScene(test::sceneWithMeshes({test::triangleSoup(1000, 0.05f, 63)}));
    EXPECT_NO_THROW(checkGpuBudget(g, std::size_t{128} << 20));
    // The limit applies per buffer: the largest buffer exactly at the limit passes, one byte less fails.
    std::size_t largest = 0;
    for (const GpuBuffer& b : gpuBytes(g))
        if (b.binding >= 0) largest = std::max(largest, b.bytes);
    EXPECT_NO_THROW(checkGpuBudget(g, largest));
    EXPECT_THROW(checkGpuBudget(g, largest - 1), InputError);
    // 40,000 bytes: the first buffer over it (binding order) is named with its size and the limit.
    const std::size_t nodeBytes = 64 * g.bvh.nodes.size();
    ASSERT_GT(nodeBytes, 40000u);
    try {
        checkGpuBudget(g, 40000);
        ADD_FAILURE() << "budget not enforced";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("buffer bvh_nodes is " + std::to_string(nodeBytes) + " bytes"));
        EXPECT_THAT(e.what(), HasSubstr("over this GL's limit of 40000 bytes (39.1 KiB)"));
    }
}

} // namespace
} // namespace eyesim::bvh
