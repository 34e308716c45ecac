// The committed example scene (assets/scenes/example.json) loads, and its glTF and OBJ parts
// land where their transforms put them (bounds computed by hand from the files).
#include <cmath>

#include <gtest/gtest.h>

#include "scene/load.h"
#include "scene/mesh_utils.h"

namespace eyesim::scene {
namespace {

const Mesh* find(const Scene& s, const std::string& name, int nth = 0) {
    for (const Mesh& m : s.meshes)
        if (m.name == name && nth-- == 0) return &m;
    return nullptr;
}

TEST(ExampleAssets, ExampleSceneLoads) {
    const Scene s = loadScene(EYESIM_SOURCE_DIR "/assets/scenes/example.json");
    EXPECT_EQ(s.name, "example room");
    // floor, 2 spheres, picture, cube, 2 pyramid instances, lamp.
    EXPECT_EQ(s.meshes.size(), 8u);
    EXPECT_EQ(s.lights.size(), 3u);

    // pyramid.gltf: base ±0.5, apex 1. Node 0 plain; node 1 = T(1.5,0,0)·Ry(45°)·S(0.5), whose
    // base corners reach 0.25·√2 from its axis. Both moved by (−2, 0, −4).
    Bounds pyramids;
    for (int i = 0; i < 2; ++i) {
        const Mesh* m = find(s, "pyramid", i);
        ASSERT_NE(m, nullptr);
        pyramids.extend(meshBounds(*m));
    }
    const float r = 0.25f * std::sqrt(2.0f);
    EXPECT_NEAR(pyramids.min.x, -2.5f, 1e-5f);
    EXPECT_NEAR(pyramids.max.x, -0.5f + r, 1e-5f);
    EXPECT_NEAR(pyramids.min.y, 0.0f, 1e-5f);
    EXPECT_NEAR(pyramids.max.y, 1.0f, 1e-5f);
    EXPECT_NEAR(pyramids.min.z, -4.5f, 1e-5f);
    EXPECT_NEAR(pyramids.max.z, -3.5f, 1e-5f);
    EXPECT_EQ(find(s, "pyramid", 0)->indices.size(), 18u); // 2 base + 4 side triangles

    // cube.obj: a 1 m cube of quads (12 triangles), scaled 0.5, turned 30° about Y, centred at
    // (1.2, 0.25, −3): its x half-extent is 0.25·(cos 30° + sin 30°).
    const Mesh* cube = find(s, "cube");
    ASSERT_NE(cube, nullptr);
    EXPECT_EQ(cube->indices.size(), 36u);
    const Bounds cb = meshBounds(*cube);
    const float hx = 0.25f * (std::cos(glm::radians(30.0f)) + std::sin(glm::radians(30.0f)));
    EXPECT_NEAR(cb.min.x, 1.2f - hx, 1e-5f);
    EXPECT_NEAR(cb.max.x, 1.2f + hx, 1e-5f);
    EXPECT_NEAR(cb.min.y, 0.0f, 1e-5f);
    EXPECT_NEAR(cb.max.y, 0.5f, 1e-5f);

    // The picture: 256 × 128 px at 1 m wide.
    const Mesh* chart = find(s, "chart");
    ASSERT_NE(chart, nullptr);
    const Bounds pb = meshBounds(*chart);
    EXPECT_NEAR(pb.max.x - pb.min.x, 1.0f, 1e-6f);
    EXPECT_NEAR(pb.max.y - pb.min.y, 0.5f, 1e-6f);
}

TEST(ExampleAssets, BareModelsLoadFramed) {
    for (const char* file : {"/assets/scenes/models/pyramid.gltf", "/assets/scenes/models/cube.obj"}) {
        const Scene s = loadScene(std::string(EYESIM_SOURCE_DIR) + file);
        EXPECT_FALSE(s.meshes.empty()) << file;
        EXPECT_GT(s.fixationDistanceM, 0.0) << file;
    }
}

} // namespace
} // namespace eyesim::scene
