// Mesh helpers: area-weighted normals, the inverse-transpose normal transform, winding under
// mirroring, ear clipping, and validateScene's messages.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "scene/mesh_utils.h"
#include "test_files.h"

namespace eyesim::scene {
namespace {

using test::inputErrorOf;

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(MeshUtils, NormalsAreAreaWeighted) {
    // Vertex 0 is shared by a triangle of area 0.5 facing +Z and one of area 1.5 facing +X:
    // its normal is ∝ 0.5·(0,0,1) + 1.5·(1,0,0) = (3, 0, 1)/√10.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {0, 3, 0}};
    m.indices = {0, 1, 2, 0, 3, 4};
    generateNormals(m);
    expectNear(m.normals[0], glm::vec3(3, 0, 1) / std::sqrt(10.0f));
    expectNear(m.normals[1], {0, 0, 1});
    expectNear(m.normals[3], {1, 0, 0});
}

TEST(MeshUtils, NormalsUseTheInverseTranspose) {
    // Triangle in the plane x + y + z = 1, scaled ×2 along x: the true normal of the scaled
    // triangle is (1, 2, 2)/3, which is diag(1/2, 1, 1)·(1, 1, 1) normalised.
    Mesh m;
    m.positions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 1, 2};
    generateNormals(m);
    transformMesh(m, glm::mat4(glm::vec4(2, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1)));
    expectNear(m.positions[0], {2, 0, 0});
    for (const glm::vec3& n : m.normals) expectNear(n, glm::vec3(1, 2, 2) / 3.0f);
}

TEST(MeshUtils, MirroringFlipsTheWinding) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    generateNormals(m);
    transformMesh(m, glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 0, 1)));
    const glm::vec3 face = glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]], m.positions[m.indices[2]] - m.positions[m.indices[0]]);
    expectNear(m.normals[0], {0, 0, -1});
    EXPECT_GT(glm::dot(face, m.normals[0]), 0.0f);
    EXPECT_THROW(transformMesh(m, glm::mat4(0.0f)), InputError);
}

TEST(MeshUtils, EarClippingKeepsAreaAndUsesOnlyPolygonVertices) {
    // A U shape (a 3×2 rectangle with a 1×1 notch cut from the top middle, area 5), traced
    // counter-clockwise and clockwise: both must give n − 2 triangles covering exactly that area.
    const std::vector<glm::vec3> p = {{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {2, 2, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    for (bool reverse : {false, true}) {
        std::vector<std::uint32_t> poly = {0, 1, 2, 3, 4, 5, 6, 7};
        if (reverse) std::reverse(poly.begin(), poly.end());
        std::vector<std::uint32_t> tris;
        triangulatePolygon(p, poly, tris);
        ASSERT_EQ(tris.size(), 3u * 6u);
        double area = 0.0;
        for (std::size_t t = 0; t < tris.size(); t += 3)
            area += 0.5 * glm::length(glm::cross(p[tris[t + 1]] - p[tris[t]], p[tris[t + 2]] - p[tris[t]]));
        EXPECT_NEAR(area, 5.0, 1e-6);
    }
}

Scene validScene() {
    Scene s;
    s.materials.push_back({});
    Mesh m;
    m.name = "m";
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    s.meshes.push_back(m);
    return s;
}

TEST(ValidateScene, AcceptsAValidScene) { EXPECT_NO_THROW(validateScene(validScene(), "s.json")); }

TEST(ValidateScene, NamesTheSourceMeshAndElement) {
    auto expect = [](const Scene& s, const std::string& text) {
        const std::string m = inputErrorOf([&] { validateScene(s, "s.json"); });
        EXPECT_NE(m.find(text), std::string::npos) << m;
    };
    Scene s = validScene();
    s.meshes[0].indices[2] = 5;
    expect(s, "s.json: meshes[0] \"m\": indices[2]: 5 is out of range (mesh has 3 vertices)");
    s = validScene();
    s.meshes[0].indices.push_back(0);
    expect(s, "4 indices is not a multiple of 3");
    s = validScene();
    s.meshes[0].positions[1].y = std::numeric_limits<float>::quiet_NaN();
    expect(s, "meshes[0] \"m\": positions[1]");
    s = validScene();
    s.meshes[0].positions[2].z = -1.5e6f;
    expect(s, "outside ±1e6 m");
    s = validScene();
    s.meshes[0].material = 3;
    expect(s, "material 3 is out of range (scene has 1 materials)");
    s = validScene();
    s.materials[0].texture = 0;
    expect(s, "materials[0]: texture 0 is out of range (scene has 0 textures)");
    s = validScene();
    s.textures.push_back({"t.png", 2, 2, std::vector<std::uint8_t>(15)});
    expect(s, "textures[0] \"t.png\": 15 bytes for 2×2 RGBA8");
    s = validScene();
    s.meshes[0].normals = {{0, 0, 1}};
    expect(s, "1 normals for 3 vertices");
    s = validScene();
    s.lights.push_back({});
    s.lights[0].kind = LightKind::Rect;
    expect(s, "lights[0]: edgeU and edgeV span no area");
    s = validScene();
    s.eye.up = glm::normalize(s.eye.lookAt - s.eye.position);
    expect(s, "eye: up");
    s = validScene();
    s.fixationDistanceM = 0.0;
    expect(s, "fixationDistanceM");
}

} // namespace
} // namespace eyesim::scene
