// buildGpuScene: check the scene, gather triangles, build the BVH, write the leaf-ordered
// std430 arrays, convert materials and lights, pack textures, validate.
#include "render/gpu_scene.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bvh/four_wide.h"
#include "bvh/validate.h"
#include "core/error.h"
#include "core/message_text.h"
#include "render/gpu_materials.h"
#include "scene/mesh_utils.h"
#include "render/texture_pack.h"

namespace eyesim::render {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError("GPU scene: " + what); }

std::string at(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

void checkSize(std::size_t size, std::size_t expected, const char* array) {
    if (size != expected)
        fail(std::string(array) + " has " + std::to_string(size) + " entries, expected " + std::to_string(expected) +
             " (one per triangle)");
}

bool finite(const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

struct TriangleRef {
    std::uint32_t mesh;
    std::uint32_t primitive;
};

std::string str(const glm::vec3& v) {
    std::ostringstream s;
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string named(const std::string& prefix, std::size_t index, const std::string& name) {
    std::string s = prefix + "[" + std::to_string(index) + "]";
    if (!name.empty()) s += " '" + name + "'";
    return s;
}

// Every index and number of every mesh and texture; throws InputError at the first problem.
void checkScene(const scene::Scene& scene, const std::string& where) {
    std::size_t triangles = 0;
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
        const scene::Texture& tex = scene.textures[t];
        const std::string at = where + ": " + named("textures", t, tex.name);
        if (tex.width < 1 || tex.width > kMaxTextureDimension || tex.height < 1 || tex.height > kMaxTextureDimension)
            throw InputError(at + ": size " + std::to_string(tex.width) + "×" + std::to_string(tex.height) +
                             " is outside 1–" + std::to_string(kMaxTextureDimension) + " per side");
        const std::size_t expected = static_cast<std::size_t>(tex.width) * static_cast<std::size_t>(tex.height) * 4;
        if (tex.rgba.size() != expected)
            throw InputError(at + ": holds " + std::to_string(tex.rgba.size()) + " bytes, " +
                             std::to_string(tex.width) + "×" + std::to_string(tex.height) + " RGBA8 needs " +
                             std::to_string(expected));
    }
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const scene::Mesh& mesh = scene.meshes[m];
        const std::string at = where + ": " + named("meshes", m, mesh.name);
        const std::size_t nv = mesh.positions.size();
        if (mesh.material < 0 || static_cast<std::size_t>(mesh.material) >= scene.materials.size())
            throw InputError(at + ".material: " + std::to_string(mesh.material) + " is out of range (scene has " +
                             std::to_string(scene.materials.size()) + " materials)");
        if (mesh.indices.size() % 3 != 0)
            throw InputError(at + ".indices: " + std::to_string(mesh.indices.size()) +
                             " indices is not a multiple of 3 (triangles)");
        if (!mesh.normals.empty() && mesh.normals.size() != nv)
            throw InputError(at + ".normals: " + std::to_string(mesh.normals.size()) + " normals for " +
                             std::to_string(nv) + " positions (need 0 or one per position)");
        if (!mesh.uvs.empty() && mesh.uvs.size() != nv)
            throw InputError(at + ".uvs: " + std::to_string(mesh.uvs.size()) + " texture coordinates for " +
                             std::to_string(nv) + " positions (need 0 or one per position)");
        for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
            if (mesh.indices[i] >= nv)
                throw InputError(at + ".indices[" + std::to_string(i) + "]: " + std::to_string(mesh.indices[i]) +
                                 " is out of range (mesh has " + std::to_string(nv) + " vertices)");
        }
        for (std::size_t i = 0; i < nv; ++i) {
            const glm::vec3& p = mesh.positions[i];
            if (!finite(p) || std::abs(p.x) > kMaxCoordinateM || std::abs(p.y) > kMaxCoordinateM ||
                std::abs(p.z) > kMaxCoordinateM)
                throw InputError(at + ".positions[" + std::to_string(i) + "]: " + str(p) +
                                 " must be finite and within ±1e6 m");
        }
        for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
            if (!finite(mesh.normals[i]))
                throw InputError(at + ".normals[" + std::to_string(i) + "]: " + str(mesh.normals[i]) + " is not finite");
        }
        for (std::size_t i = 0; i < mesh.uvs.size(); ++i) {
            if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y))
                throw InputError(at + ".uvs[" + std::to_string(i) + "] is not finite");
        }
        triangles += mesh.indices.size() / 3;
        if (triangles > kMaxTriangles)
            throw InputError(where + ": more than " + std::to_string(kMaxTriangles) + " triangles (at " + at + ")");
    }
}

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    return len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

} // namespace

GpuScene buildGpuScene(const scene::Scene& scene, const GpuSceneOptions& options) {
    const std::string where = scene.name.empty() ? std::string("scene") : scene.name;
    if (options.maxTextureSize < 1 || options.maxTextureSize > kMaxTextureDimension)
        throw InputError("maxTextureSize: " + std::to_string(options.maxTextureSize) + " is outside 1–" +
                         std::to_string(kMaxTextureDimension));
    checkScene(scene, where);

    GpuScene gpuScene;
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        gpuScene.materials.push_back(toGpuMaterial(scene.materials[i], scene.textures.size(),
                                                   where + ": " + named("materials", i, scene.materials[i].name)));
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        gpuScene.lights.push_back(toGpuLight(scene.lights[i], where + ": lights[" + std::to_string(i) + "]"));
    gpuScene.globals = toGpuGlobals(scene, where);

    // Triangles in scene order, then the BVH and the leaf order.
    std::vector<TriangleRef> refs;
    std::vector<bvh::Triangle> triangles;
    std::size_t triangleCount = 0;
    for (const scene::Mesh& mesh : scene.meshes) triangleCount += mesh.indices.size() / 3;
    refs.reserve(triangleCount);
    triangles.reserve(triangleCount);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const scene::Mesh& mesh = scene.meshes[m];
        for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
            const bvh::Triangle tri{mesh.positions[mesh.indices[3 * t]], mesh.positions[mesh.indices[3 * t + 1]],
                                    mesh.positions[mesh.indices[3 * t + 2]]};
            if (scene::hasZeroArea(tri[0], tri[1], tri[2])) {
                ++gpuScene.degenerateTriangles;
                continue;
            }
            triangles.push_back(tri);
            refs.push_back({static_cast<std::uint32_t>(m), static_cast<std::uint32_t>(t)});
        }
    }
    triangleCount = triangles.size();
    // The builders are given checked, finite, non-degenerate triangles; should one still fail,
    // the scene's data is what it failed on.
    bvh::TriangleBvhBuild built;
    try {
        built = bvh::buildTriangleBvh(triangles, options.builder, options.settings);
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw InputError(escapeText(where) + ": the BVH could not be built over its " + std::to_string(triangleCount) +
                         " triangles: " + e.what());
    }
    gpuScene.bvh = std::move(built.bvh);

    // Shading attributes in leaf order.
    gpuScene.triNormals.resize(triangleCount);
    gpuScene.triUVs.resize(triangleCount);
    gpuScene.triInfo.resize(triangleCount);
    for (std::size_t slot = 0; slot < triangleCount; ++slot) {
        const TriangleRef ref = refs[built.triangleOrder[slot]];
        const scene::Mesh& mesh = scene.meshes[ref.mesh];
        const std::uint32_t* idx = &mesh.indices[3 * static_cast<std::size_t>(ref.primitive)];
        const glm::vec3 p[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};

        const glm::vec3 face = faceNormal(p[0], p[1], p[2]);
        glm::vec4 n[3];
        for (int k = 0; k < 3; ++k) {
            glm::vec3 nk = face;
            if (!mesh.normals.empty()) {
                const glm::vec3 given = mesh.normals[idx[k]];
                const float len = glm::length(given);
                if (len > 0.0f && std::isfinite(len)) nk = given / len;
            }
            n[k] = glm::vec4(nk, 0.0f);
        }
        gpuScene.triNormals[slot] = {n[0], n[1], n[2]};

        if (mesh.uvs.empty()) {
            gpuScene.triUVs[slot] = {glm::vec4(0.0f), glm::vec4(0.0f)};
        } else {
            const glm::vec2 a = mesh.uvs[idx[0]], b = mesh.uvs[idx[1]], c = mesh.uvs[idx[2]];
            gpuScene.triUVs[slot] = {glm::vec4(a, b), glm::vec4(c, 0.0f, 0.0f)};
        }
        gpuScene.triInfo[slot] = {static_cast<std::uint32_t>(mesh.material), ref.mesh, ref.primitive, 0u};
    }

    // Textures: one layer per scene texture; materials learn where theirs sits in the layer.
    PackedTextures packed = packTextures(scene.textures, options.maxTextureSize, options.maxTextureBytes);
    gpuScene.textures = std::move(packed.array);
    for (gpu::Material& m : gpuScene.materials) {
        if (m.textureLayer != ES_NO_TEXTURE) m.uvTransform = packed.uvTransforms[m.textureLayer];
    }

    gpuScene.globals.counts = glm::uvec4(static_cast<std::uint32_t>(gpuScene.bvh.nodes.size()),
                                         static_cast<std::uint32_t>(triangleCount),
                                         static_cast<std::uint32_t>(gpuScene.materials.size()),
                                         static_cast<std::uint32_t>(gpuScene.lights.size()));
    bvh::validateTriangleBvh(gpuScene.bvh); // the collapse follows the tree's indices
    gpuScene.wideNodes = bvh::quantiseFourWide(bvh::collapseToFourWide(gpuScene.bvh.nodes));
    validateGpuScene(gpuScene);
    return gpuScene;
}

void validateGpuScene(const GpuScene& scene) {
    bvh::validateTriangleBvh(scene.bvh);
    const std::size_t nodeCount = scene.bvh.nodes.size();
    const std::size_t triCount = scene.bvh.triVerts.size();
    bvh::validateQuantisedFourWide(scene.wideNodes, triCount);
    checkSize(scene.triNormals.size(), triCount, "triNormals");
    checkSize(scene.triUVs.size(), triCount, "triUVs");
    checkSize(scene.triInfo.size(), triCount, "triInfo");

    const glm::uvec4 c = scene.globals.counts;
    const glm::uvec4 expectedCounts(static_cast<std::uint32_t>(nodeCount), static_cast<std::uint32_t>(triCount),
                                    static_cast<std::uint32_t>(scene.materials.size()),
                                    static_cast<std::uint32_t>(scene.lights.size()));
    if (c != expectedCounts)
        fail("globals.counts (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) +
             ", " + std::to_string(c.w) + ") do not match the arrays (" + std::to_string(expectedCounts.x) + ", " +
             std::to_string(expectedCounts.y) + ", " + std::to_string(expectedCounts.z) + ", " +
             std::to_string(expectedCounts.w) + ")");

    for (std::size_t i = 0; i < triCount; ++i) {
        const std::uint32_t m = scene.triInfo[i].material;
        if (m >= scene.materials.size())
            fail(at("triInfo", i) + ".material: " + std::to_string(m) + " is out of range (" +
                 std::to_string(scene.materials.size()) + " materials)");
    }

    // Materials and textures.
    const TextureArray& tex = scene.textures;
    if (tex.width < 0 || tex.height < 0 || tex.layers < 0 ||
        tex.rgba.size() != static_cast<std::size_t>(tex.width) * static_cast<std::size_t>(tex.height) * 4 *
                               static_cast<std::size_t>(tex.layers))
        fail("textures: " + std::to_string(tex.rgba.size()) + " bytes do not match " + std::to_string(tex.width) +
             "×" + std::to_string(tex.height) + "×" + std::to_string(tex.layers) + " RGBA8");
    constexpr std::uint32_t kKnownFlags = ES_MATERIAL_UNLIT | ES_MATERIAL_MIRROR | ES_MATERIAL_DIELECTRIC |
                                          ES_MATERIAL_TWO_SIDED;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const gpu::Material& m = scene.materials[i];
        if (m.textureLayer != ES_NO_TEXTURE && m.textureLayer >= static_cast<std::uint32_t>(tex.layers))
            fail(at("materials", i) + ".textureLayer: " + std::to_string(m.textureLayer) + " is out of range (" +
                 std::to_string(tex.layers) + " layers)");
        if ((m.flags & ~kKnownFlags) != 0) fail(at("materials", i) + ".flags: unknown bits " + std::to_string(m.flags));
        if (!finite(m.diffuse) || !finite(m.specular) || !finite(m.emission) || !finite(m.reflectance) ||
            !std::isfinite(m.ior) || !std::isfinite(m.shininess) || !finite(m.uvTransform))
            fail(at("materials", i) + ": a value is not finite");
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const gpu::Light& l = scene.lights[i];
        if (l.type > ES_LIGHT_RECT)
            fail(at("lights", i) + ".type: " + std::to_string(l.type) + " is outside 0–" + std::to_string(ES_LIGHT_RECT));
        if (!finite(l.position) || !finite(l.direction) || !finite(l.intensity) || !finite(l.edgeU) ||
            !finite(l.edgeV) || !std::isfinite(l.cosInner) || !std::isfinite(l.cosOuter))
            fail(at("lights", i) + ": a value is not finite");
    }
}

} // namespace eyesim::render
