#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bvh/validate.h"
#include "core/error.h"

namespace eyesim::bvh {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError("GPU scene: " + what); }

std::string at(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

void checkSize(std::size_t size, std::size_t expected, const char* array) {
    if (size != expected)
        fail(std::string(array) + " has " + std::to_string(size) + " entries, expected " + std::to_string(expected) +
             " (one per triangle)");
}

} // namespace

void validateGpuScene(const GpuScene& scene) {
    const std::size_t nodeCount = scene.nodes.size();
    const std::size_t triCount = scene.triVerts.size();
    if (nodeCount == 0) fail("nodes is empty (the root node 0 must exist)");
    checkSize(scene.triNormals.size(), triCount, "triNormals");
    checkSize(scene.triUVs.size(), triCount, "triUVs");
    checkSize(scene.triInfo.size(), triCount, "triInfo");
    if (nodeCount >= ES_INVALID_INDEX || triCount >= ES_INVALID_INDEX) fail("more than 2^32 - 2 nodes or triangles");

    const glm::uvec4 c = scene.globals.counts;
    const glm::uvec4 expectedCounts(static_cast<std::uint32_t>(nodeCount), static_cast<std::uint32_t>(triCount),
                                    static_cast<std::uint32_t>(scene.materials.size()),
                                    static_cast<std::uint32_t>(scene.lights.size()));
    if (c != expectedCounts)
        fail("globals.counts (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) +
             ", " + std::to_string(c.w) + ") do not match the arrays (" + std::to_string(expectedCounts.x) + ", " +
             std::to_string(expectedCounts.y) + ", " + std::to_string(expectedCounts.z) + ", " +
             std::to_string(expectedCounts.w) + ")");

    // Nodes: walk from the root; a node entered twice means a cycle or a shared subtree.
    std::vector<int> depthOf(nodeCount, 0);
    std::vector<std::uint32_t> work{0u};
    depthOf[0] = 1;
    while (!work.empty()) {
        const std::uint32_t index = work.back();
        work.pop_back();
        const gpu::BvhNode& n = scene.nodes[index];
        const int depth = depthOf[index];
        if (depth >= ES_BVH_STACK_SIZE)
            fail(at("nodes", index) + " is at depth " + std::to_string(depth) + ", the traversal stack allows < " +
                 std::to_string(ES_BVH_STACK_SIZE));
        const struct {
            const char* name;
            std::uint32_t child, count;
            glm::vec3 mn, mx;
        } children[2] = {{"left", n.left, n.leftCount, n.leftMin, n.leftMax},
                         {"right", n.right, n.rightCount, n.rightMin, n.rightMax}};
        for (const auto& ch : children) {
            const std::string field = at("nodes", index) + "." + ch.name;
            if (ch.count == 0 && ch.child == ES_INVALID_INDEX) {
                // Absent: the box must be inverted so no traversal can enter it.
                if (!(ch.mn.x > ch.mx.x || ch.mn.y > ch.mx.y || ch.mn.z > ch.mx.z))
                    fail(field + ": an absent child must have an inverted (empty) box");
                continue;
            }
            if (!finite(ch.mn) || !finite(ch.mx) || ch.mn.x > ch.mx.x || ch.mn.y > ch.mx.y || ch.mn.z > ch.mx.z)
                fail(field + ": box is not finite with min ≤ max");
            if (ch.count > 0) {
                if (static_cast<std::uint64_t>(ch.child) + ch.count > triCount)
                    fail(field + ": triangles [" + std::to_string(ch.child) + ", " +
                         std::to_string(static_cast<std::uint64_t>(ch.child) + ch.count) + ") run past the end (" +
                         std::to_string(triCount) + " triangles)");
                continue;
            }
            if (ch.child >= nodeCount)
                fail(field + ": " + std::to_string(ch.child) + " is out of range (" + std::to_string(nodeCount) +
                     " nodes)");
            if (depthOf[ch.child] != 0)
                fail(field + ": node " + std::to_string(ch.child) +
                     " is reached a second time (a cycle or a shared subtree)");
            depthOf[ch.child] = depth + 1;
            work.push_back(ch.child);
        }
    }

    // Triangles.
    for (std::size_t i = 0; i < triCount; ++i) {
        const gpu::TriVerts& v = scene.triVerts[i];
        if (!finite(v.v0) || !finite(v.v1) || !finite(v.v2)) fail(at("triVerts", i) + ": vertex is not finite");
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

} // namespace eyesim::bvh
