// glTF import: node transforms (TRS, matrix, nested) and instancing give hand-computed world
// positions and bounds; .gltf with embedded / external buffers and .glb load identically;
// index types, strides, strips; materials; every malformed input is an InputError naming the
// file and the place.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "scene/gltf_import.h"
#include "scene/load.h"
#include "scene/mesh_utils.h"
#include "test_files.h"

namespace eyesim::scene {
namespace {

using test::Gltf;
using test::inputErrorOf;
using test::TempDir;
using nlohmann::json;

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// One triangle (0,0,0) (1,0,0) (0,1,0), u16 indices, used by four nodes:
//   node 0: translation (10, 0, 0)
//   node 1: matrix = scale 2 then translate (0, 5, 0)   (column-major)
//   node 2: T(0,0,−4) · R(90° about Z) · S(3)   — no mesh, parent of
//   node 3: translation (1, 0, 0)                         (nested)
Gltf transformsModel() {
    Gltf g;
    const int pos = g.accessorFor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, test::kFloat, 3, "VEC3");
    const int idx = g.accessorFor(std::vector<std::uint16_t>{0, 1, 2}, test::kU16, 3, "SCALAR");
    g.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}});
    g.node({{"mesh", 0}, {"translation", {10, 0, 0}}});
    g.node({{"mesh", 0}, {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 5, 0, 1}}});
    const double h = std::sqrt(0.5);
    g.node({{"children", {3}}, {"translation", {0, 0, -4}}, {"rotation", {0, 0, h, h}}, {"scale", {3, 3, 3}}});
    g.node({{"mesh", 0}, {"translation", {1, 0, 0}}});
    g.scene({0, 1, 2});
    return g;
}

void checkTransforms(const Scene& s) {
    ASSERT_EQ(s.meshes.size(), 3u); // one mesh, three instances
    EXPECT_EQ(triangleCount(s), 3u);
    // node 0: v + (10, 0, 0)
    expectNear(s.meshes[0].positions[0], {10, 0, 0});
    expectNear(s.meshes[0].positions[1], {11, 0, 0});
    expectNear(s.meshes[0].positions[2], {10, 1, 0});
    // node 1: 2v + (0, 5, 0)
    expectNear(s.meshes[1].positions[0], {0, 5, 0});
    expectNear(s.meshes[1].positions[1], {2, 5, 0});
    expectNear(s.meshes[1].positions[2], {0, 7, 0});
    // node 3 in node 2: v → v + (1,0,0) → ×3 → (x, y) ↦ (−y, x) → + (0, 0, −4)
    expectNear(s.meshes[2].positions[0], {0, 3, -4});
    expectNear(s.meshes[2].positions[1], {0, 6, -4});
    expectNear(s.meshes[2].positions[2], {-3, 3, -4});
    const Bounds b = sceneBounds(s);
    expectNear(b.min, {-3, 0, -4});
    expectNear(b.max, {11, 7, 0});
    // Normals were generated (no NORMAL attribute) and rotate with the node: all ±Z here.
    for (const Mesh& m : s.meshes)
        for (const glm::vec3& n : m.normals) EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-5f);
}

TEST(GltfImport, NodeTransformsNestingAndInstancing) {
    TempDir dir;
    Scene s;
    importGltf(transformsModel().writeEmbedded(dir / "t.gltf"), glm::mat4(1.0f), s);
    checkTransforms(s);
}

TEST(GltfImport, OuterTransformAppliesAfterNodes) {
    TempDir dir;
    Scene s;
    glm::mat4 shift(1.0f);
    shift[3] = glm::vec4(0, 0, -100, 1);
    importGltf(transformsModel().writeEmbedded(dir / "t.gltf"), shift, s);
    const Bounds b = sceneBounds(s);
    expectNear(b.min, {-3, 0, -104});
    expectNear(b.max, {11, 7, -100});
}

TEST(GltfImport, EmbeddedExternalAndGlbLoadIdentically) {
    TempDir dir;
    const Gltf g = transformsModel();
    Scene a, b, c;
    importGltf(g.writeEmbedded(dir / "embedded.gltf"), glm::mat4(1.0f), a);
    importGltf(g.writeExternal(dir / "external.gltf", "external data.bin"), glm::mat4(1.0f), b);
    importGltf(g.writeGlb(dir / "binary.glb"), glm::mat4(1.0f), c);
    checkTransforms(a);
    for (const Scene* other : {&b, &c}) {
        ASSERT_EQ(other->meshes.size(), a.meshes.size());
        for (std::size_t i = 0; i < a.meshes.size(); ++i) {
            EXPECT_EQ(other->meshes[i].positions, a.meshes[i].positions);
            EXPECT_EQ(other->meshes[i].indices, a.meshes[i].indices);
        }
    }
}

TEST(GltfImport, ScenelessFileUsesRootNodes) {
    TempDir dir;
    Gltf g = transformsModel();
    g.doc.erase("scenes");
    g.doc.erase("scene");
    Scene s;
    importGltf(g.writeEmbedded(dir / "t.gltf"), glm::mat4(1.0f), s);
    checkTransforms(s); // roots are nodes 0, 1, 2 (3 is a child)
}

// A unit quad as two triangles: 0 1 2, 0 2 3.
const std::vector<float> kQuad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
const std::vector<std::uint32_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

template <typename T>
Scene quadWithIndices(int componentType) {
    TempDir dir;
    Gltf g;
    const int pos = g.accessorFor(kQuad, test::kFloat, 4, "VEC3");
    const int idx = g.accessorFor(std::vector<T>(kQuadIndices.begin(), kQuadIndices.end()), componentType, 6, "SCALAR");
    g.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}});
    g.node({{"mesh", 0}});
    Scene s;
    importGltf(g.writeGlb(dir / "q.glb"), glm::mat4(1.0f), s);
    return s;
}

TEST(GltfImport, IndexTypesU8U16U32) {
    for (const Scene& s : {quadWithIndices<std::uint8_t>(test::kU8), quadWithIndices<std::uint16_t>(test::kU16),
                           quadWithIndices<std::uint32_t>(test::kU32)}) {
        ASSERT_EQ(s.meshes.size(), 1u);
        EXPECT_EQ(s.meshes[0].indices, kQuadIndices);
        EXPECT_EQ(s.meshes[0].positions.size(), 4u);
    }
}

TEST(GltfImport, MissingIndicesMeansSequential) {
    TempDir dir;
    Gltf g;
    // Six vertices, two triangles, no index accessor.
    const int pos = g.accessorFor(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0}, test::kFloat, 6, "VEC3");
    g.mesh({{"attributes", {{"POSITION", pos}}}});
    g.node({{"mesh", 0}});
    Scene s;
    importGltf(g.writeEmbedded(dir / "n.gltf"), glm::mat4(1.0f), s);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(GltfImport, InterleavedByteStride) {
    TempDir dir;
    Gltf g;
    // position xyz, normal xyz, uv — 32-byte stride; normals point −Z to tell them from generated ones.
    std::vector<float> v;
    for (int i = 0; i < 4; ++i) {
        v.insert(v.end(), {kQuad[3 * i], kQuad[3 * i + 1], kQuad[3 * i + 2], 0, 0, -1, kQuad[3 * i], kQuad[3 * i + 1]});
    }
    const std::size_t off = g.append(v);
    const int view = g.view(off, v.size() * 4, 32);
    const int pos = g.accessor(view, 0, test::kFloat, 4, "VEC3");
    const int nrm = g.accessor(view, 12, test::kFloat, 4, "VEC3");
    const int uv = g.accessor(view, 24, test::kFloat, 4, "VEC2");
    const int idx = g.accessorFor(kQuadIndices, test::kU32, 6, "SCALAR");
    g.mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}}, {"indices", idx}});
    g.node({{"mesh", 0}});
    Scene s;
    importGltf(g.writeEmbedded(dir / "s.gltf"), glm::mat4(1.0f), s);
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.positions.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        expectNear(m.positions[static_cast<std::size_t>(i)], {kQuad[3 * i], kQuad[3 * i + 1], kQuad[3 * i + 2]});
        expectNear(m.normals[static_cast<std::size_t>(i)], {0, 0, -1});
        // glTF's v runs down the image; the scene's runs up.
        EXPECT_FLOAT_EQ(m.uvs[static_cast<std::size_t>(i)].x, kQuad[3 * i]);
        EXPECT_FLOAT_EQ(m.uvs[static_cast<std::size_t>(i)].y, 1.0f - kQuad[3 * i + 1]);
    }
}

TEST(GltfImport, TriangleStripAndFan) {
    TempDir dir;
    Gltf g;
    const int pos = g.accessorFor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}, test::kFloat, 5, "VEC3");
    g.mesh({{"attributes", {{"POSITION", pos}}}, {"mode", 5}});
    g.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"mode", 6}}}}});
    g.doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"mode", 1}}}}}); // lines: no surface
    g.node({{"mesh", 0}});
    g.node({{"mesh", 1}});
    g.node({{"mesh", 2}});
    Scene s;
    importGltf(g.writeEmbedded(dir / "strip.gltf"), glm::mat4(1.0f), s);
    ASSERT_EQ(s.meshes.size(), 2u);
    // Strip of 5: (0 1 2) (2 1 3) (2 3 4) — odd triangles swap to keep the winding.
    EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
    // Fan of 5: (0 1 2) (0 2 3) (0 3 4).
    EXPECT_EQ(s.meshes[1].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(GltfImport, MaterialsAndBaseColorTexture) {
    TempDir dir;
    // A 2×1 PNG: red, green.
    test::writeImage(dir / "tex.png", 2, 1, 3, std::vector<std::uint8_t>{255, 0, 0, 0, 255, 0}, OIIO::TypeDesc::UINT8);
    const std::vector<std::uint8_t> png = test::readBytes(dir / "tex.png");
    Gltf g;
    const int pos = g.accessorFor(kQuad, test::kFloat, 4, "VEC3");
    const int idx = g.accessorFor(kQuadIndices, test::kU32, 6, "SCALAR");
    for (int m = 0; m < 4; ++m) g.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"material", m}});
    g.doc["materials"] = json::array({
        {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}},
        {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.9, 0.9, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.05}}}},
        {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.0}}}},
        {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}},
    });
    // texture 0: image in a data URI; texture 1: the same PNG as an external file.
    g.doc["images"] = json::array({{{"uri", "data:image/png;base64," + test::base64(png)}}, {{"uri", "tex.png"}}});
    g.doc["textures"] = json::array({{{"source", 0}}, {{"source", 1}}});
    for (int m = 0; m < 4; ++m) g.node({{"mesh", m}});
    Scene s;
    importGltf(g.writeEmbedded(dir / "m.gltf"), glm::mat4(1.0f), s);
    ASSERT_EQ(s.meshes.size(), 4u);
    const Material& diffuse = s.materials[static_cast<std::size_t>(s.meshes[0].material)];
    EXPECT_EQ(diffuse.kind, MaterialKind::Diffuse);
    expectNear(diffuse.diffuse, {0.2f, 0.4f, 0.6f});
    EXPECT_EQ(diffuse.texture, -1);
    const Material& mirror = s.materials[static_cast<std::size_t>(s.meshes[1].material)];
    EXPECT_EQ(mirror.kind, MaterialKind::Mirror);
    expectNear(mirror.reflectance, {0.9f, 0.9f, 0.9f});
    for (int m : {2, 3}) {
        const Material& textured = s.materials[static_cast<std::size_t>(s.meshes[static_cast<std::size_t>(m)].material)];
        ASSERT_GE(textured.texture, 0);
        const Texture& t = s.textures[static_cast<std::size_t>(textured.texture)];
        EXPECT_EQ(t.width, 2);
        EXPECT_EQ(t.height, 1);
        EXPECT_EQ(t.rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255}));
    }
    EXPECT_EQ(s.textures.size(), 2u);
}

// ---------------------------------------------------------------------------------------------
// Broken input

std::string loadError(const std::filesystem::path& p) {
    return inputErrorOf([&] { (void)loadScene(p.string()); });
}

TEST(GltfImportErrors, AccessorBeyondItsBufferView) {
    TempDir dir;
    Gltf g = transformsModel();
    g.doc["accessors"][0]["count"] = 1000; // 12 000 bytes from a 36-byte view
    const auto p = g.writeEmbedded(dir / "big.gltf");
    const std::string m = loadError(p);
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    EXPECT_NE(m.find("accessors[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("exceed"), std::string::npos) << m;
}

TEST(GltfImportErrors, HugeCountDoesNotAllocate) {
    TempDir dir;
    Gltf g = transformsModel();
    g.doc["accessors"][0]["count"] = 4'000'000'000u;
    const std::string m = loadError(g.writeEmbedded(dir / "huge.gltf"));
    EXPECT_NE(m.find("accessors[0]"), std::string::npos) << m;
    g.doc["accessors"][0].erase("bufferView"); // zeros of that count: still refused before allocating
    EXPECT_FALSE(loadError(g.writeEmbedded(dir / "huge2.gltf")).empty());
}

TEST(GltfImportErrors, TooManyInstancedTriangles) {
    TempDir dir;
    Gltf g = transformsModel();
    // A node with 20 000 children, each instancing a mesh that claims 3000 triangles: 60M > 50M.
    g.doc["accessors"][1]["count"] = 9000;
    json children = json::array();
    for (int i = 0; i < 20000; ++i) children.push_back(4);
    g.node({{"mesh", 0}});
    g.doc["nodes"][2]["children"] = children;
    const std::string m = loadError(g.writeEmbedded(dir / "many.gltf"));
    EXPECT_NE(m.find("triangles"), std::string::npos) << m;
}

TEST(GltfImportErrors, IndexOutOfRange) {
    TempDir dir;
    Gltf g;
    const int pos = g.accessorFor(kQuad, test::kFloat, 4, "VEC3");
    const int idx = g.accessorFor(std::vector<std::uint16_t>{0, 1, 912}, test::kU16, 3, "SCALAR");
    g.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}});
    g.node({{"mesh", 0}});
    const auto p = g.writeGlb(dir / "oor.glb");
    const std::string m = loadError(p);
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    EXPECT_NE(m.find("meshes[0].primitives[0].indices"), std::string::npos) << m;
    EXPECT_NE(m.find("912 is out of range (POSITION has 4 vertices)"), std::string::npos) << m;
}

TEST(GltfImportErrors, NaNAndHugeVertices) {
    TempDir dir;
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), 2e6f}) {
        Gltf g;
        const int pos = g.accessorFor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, bad, 0}, test::kFloat, 3, "VEC3");
        g.mesh({{"attributes", {{"POSITION", pos}}}});
        g.node({{"mesh", 0}});
        const std::string m = loadError(g.writeGlb(dir / "bad.glb"));
        EXPECT_NE(m.find("positions[2]"), std::string::npos) << m;
        EXPECT_TRUE(m.find("not finite") != std::string::npos || m.find("outside ±1e6 m") != std::string::npos) << m;
    }
}

TEST(GltfImportErrors, MalformedJsonAndGlb) {
    TempDir dir;
    const auto p = test::writeFile(dir / "broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {");
    std::string m = loadError(p);
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    EXPECT_NE(m.find("malformed glTF"), std::string::npos) << m;

    const auto q = test::writeFile(dir / "notglb.glb", "this is not a GLB file at all");
    m = loadError(q);
    EXPECT_NE(m.find("not a GLB"), std::string::npos) << m;

    // A GLB whose header claims more bytes than the file has.
    std::vector<std::uint8_t> glb = test::readBytes(transformsModel().writeGlb(dir / "ok.glb"));
    glb.resize(glb.size() - 8);
    m = loadError(test::writeBytes(dir / "truncated.glb", glb));
    EXPECT_NE(m.find("truncated.glb"), std::string::npos) << m;
}

TEST(GltfImportErrors, MissingExternalBuffer) {
    TempDir dir;
    const auto p = transformsModel().writeExternal(dir / "ext.gltf", "data.bin");
    std::filesystem::remove(dir / "data.bin");
    const std::string m = loadError(p);
    EXPECT_NE(m.find("ext.gltf"), std::string::npos) << m;
    EXPECT_NE(m.find("data.bin"), std::string::npos) << m;
}

TEST(GltfImportErrors, BadReferences) {
    TempDir dir;
    {
        Gltf g = transformsModel();
        g.doc["nodes"][0]["mesh"] = 7;
        EXPECT_NE(loadError(g.writeEmbedded(dir / "a.gltf")).find("nodes[0].mesh: 7 is out of range"), std::string::npos);
    }
    {
        Gltf g = transformsModel();
        g.doc["nodes"][3]["children"] = {2}; // 2 → 3 → 2
        EXPECT_NE(loadError(g.writeEmbedded(dir / "b.gltf")).find("cycle"), std::string::npos);
    }
    {
        Gltf g = transformsModel();
        g.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 42;
        const std::string m = loadError(g.writeEmbedded(dir / "c.gltf"));
        EXPECT_NE(m.find("c.gltf"), std::string::npos) << m;
    }
    {
        Gltf g = transformsModel();
        g.doc["bufferViews"][0]["byteStride"] = 4; // smaller than a VEC3 float element
        const std::string m = loadError(g.writeEmbedded(dir / "d.gltf"));
        EXPECT_NE(m.find("d.gltf"), std::string::npos) << m;
    }
    {
        Gltf g = transformsModel();
        g.doc["nodes"][0]["rotation"] = {0, 0, 0, 0};
        EXPECT_NE(loadError(g.writeEmbedded(dir / "e.gltf")).find("nodes[0].rotation"), std::string::npos);
    }
}

TEST(GltfImportErrors, UndecodableAndOutOfBufferImages) {
    TempDir dir;
    Gltf base = transformsModel();
    base.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    base.doc["meshes"][0]["primitives"][0]["material"] = 0;
    base.doc["textures"] = json::array({{{"source", 0}}});
    {
        Gltf g = base;
        g.doc["images"] = json::array({{{"uri", "data:image/png;base64," + test::base64({0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5})}}});
        const std::string m = loadError(g.writeEmbedded(dir / "img1.gltf"));
        EXPECT_NE(m.find("img1.gltf: images[0]"), std::string::npos) << m;
    }
    {
        Gltf g = base;
        g.doc["images"] = json::array({{{"uri", "missing.png"}}});
        const std::string m = loadError(g.writeEmbedded(dir / "img2.gltf"));
        EXPECT_NE(m.find("missing.png: no such file"), std::string::npos) << m;
    }
    {
        Gltf g = base;
        g.view(0, 1u << 30); // a view far past the end of the buffer
        g.doc["images"] = json::array({{{"bufferView", 2}, {"mimeType", "image/png"}}});
        const std::string m = loadError(g.writeGlb(dir / "img3.glb"));
        EXPECT_NE(m.find("images[0]: bufferView 2"), std::string::npos) << m;
    }
}

} // namespace
} // namespace eyesim::scene
