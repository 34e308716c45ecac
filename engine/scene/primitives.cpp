// Procedural primitives: plane, box, UV sphere, capped cylinder. Each is built in its local frame
// with outward unit normals and UVs, then moved to world space by `transform` (positions by the
// matrix, normals by its inverse transpose, renormalised). Triangles wind counter-clockwise seen
// from the side the normal points to.
#include "scene/primitives.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>

#include "core/error.h"

namespace eyesim::scene {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Appends one vertex and returns its index.
std::uint32_t addVertex(Mesh& mesh, const glm::vec3& position, const glm::vec3& normal, const glm::vec2& uv) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    mesh.uvs.push_back(uv);
    return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

void addTriangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.push_back(a);
    mesh.indices.push_back(b);
    mesh.indices.push_back(c);
}

// A quad with corners origin, origin+u, origin+u+v, origin+v; normal u×v (normalised), UV (0,0)
// at origin and (1,1) at origin+u+v.
void addQuad(Mesh& mesh, const glm::vec3& origin, const glm::vec3& u, const glm::vec3& v) {
    const glm::vec3 normal = glm::normalize(glm::cross(u, v));
    const std::uint32_t i0 = addVertex(mesh, origin, normal, {0.0f, 0.0f});
    const std::uint32_t i1 = addVertex(mesh, origin + u, normal, {1.0f, 0.0f});
    const std::uint32_t i2 = addVertex(mesh, origin + u + v, normal, {1.0f, 1.0f});
    const std::uint32_t i3 = addVertex(mesh, origin + v, normal, {0.0f, 1.0f});
    addTriangle(mesh, i0, i1, i2);
    addTriangle(mesh, i0, i2, i3);
}

void requirePositive(const char* what, float value) {
    if (!(value > 0.0f) || !std::isfinite(value)) {
        throw InputError(std::string(what) + ": " + std::to_string(value) + " must be a positive finite length in metres");
    }
}

void requireCount(const char* what, int value, int minimum, int maximum) {
    if (value < minimum || value > maximum) {
        throw InputError(std::string(what) + ": " + std::to_string(value) + " is outside " + std::to_string(minimum) +
                         "–" + std::to_string(maximum));
    }
}

// Moves a local-space mesh to world space.
Mesh transformed(Mesh mesh, const glm::mat4& transform) {
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    // A mirroring transform flips the winding; swap two indices per triangle to keep it CCW.
    const bool mirrored = glm::determinant(glm::mat3(transform)) < 0.0f;
    for (glm::vec3& p : mesh.positions) {
        p = glm::vec3(transform * glm::vec4(p, 1.0f));
    }
    for (glm::vec3& n : mesh.normals) {
        n = glm::normalize(normalMatrix * n);
    }
    if (mirrored) {
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
        }
    }
    return mesh;
}

constexpr int kMaxSegments = 4096; // bounds the allocation: 4096 × 4096 vertices at most

} // namespace

Mesh makePlane(float width, float height, const glm::mat4& transform) {
    requirePositive("plane width", width);
    requirePositive("plane height", height);
    Mesh mesh;
    mesh.name = "plane";
    addQuad(mesh, {-0.5f * width, -0.5f * height, 0.0f}, {width, 0.0f, 0.0f}, {0.0f, height, 0.0f});
    return transformed(std::move(mesh), transform);
}

Mesh makeBox(const glm::vec3& size, const glm::mat4& transform) {
    requirePositive("box size.x", size.x);
    requirePositive("box size.y", size.y);
    requirePositive("box size.z", size.z);
    Mesh mesh;
    mesh.name = "box";
    const glm::vec3 h = 0.5f * size;
    const glm::vec3 ex{size.x, 0.0f, 0.0f};
    const glm::vec3 ey{0.0f, size.y, 0.0f};
    const glm::vec3 ez{0.0f, 0.0f, size.z};
    // Each face: origin at its lower-left corner seen from outside, u right, v up, u×v outward.
    addQuad(mesh, {-h.x, -h.y, h.z}, ex, ey);   // +Z
    addQuad(mesh, {h.x, -h.y, -h.z}, -ex, ey);  // −Z
    addQuad(mesh, {h.x, -h.y, h.z}, -ez, ey);   // +X
    addQuad(mesh, {-h.x, -h.y, -h.z}, ez, ey);  // −X
    addQuad(mesh, {-h.x, h.y, h.z}, ex, -ez);   // +Y
    addQuad(mesh, {-h.x, -h.y, -h.z}, ex, ez);  // −Y
    return transformed(std::move(mesh), transform);
}

Mesh makeSphere(float radius, int segments, int rings, const glm::mat4& transform) {
    requirePositive("sphere radius", radius);
    requireCount("sphere segments", segments, 3, kMaxSegments);
    requireCount("sphere rings", rings, 2, kMaxSegments);
    Mesh mesh;
    mesh.name = "sphere";
    // Vertex grid (segments+1) × (rings+1): the seam column is duplicated so U runs 0→1 without
    // wrapping; V = 1 at the north pole (+Y), 0 at the south pole.
    const auto columns = static_cast<std::uint32_t>(segments + 1);
    for (int r = 0; r <= rings; ++r) {
        const float v = 1.0f - static_cast<float>(r) / static_cast<float>(rings);
        const float theta = kPi * static_cast<float>(r) / static_cast<float>(rings); // from +Y
        for (int s = 0; s <= segments; ++s) {
            const float u = static_cast<float>(s) / static_cast<float>(segments);
            const float phi = 2.0f * kPi * u;
            // Counter-clockwise around +Y seen from above, starting at +Z.
            const glm::vec3 n{std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
            addVertex(mesh, radius * n, n, {u, v});
        }
    }
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = static_cast<std::uint32_t>(r) * columns + static_cast<std::uint32_t>(s);
            const std::uint32_t b = a + columns; // one ring further south
            // Triangles that would collapse at a pole are skipped.
            if (r != 0) {
                addTriangle(mesh, a, b, a + 1);
            }
            if (r != rings - 1) {
                addTriangle(mesh, a + 1, b, b + 1);
            }
        }
    }
    return transformed(std::move(mesh), transform);
}

Mesh makeCylinder(float radius, float height, int segments, const glm::mat4& transform) {
    requirePositive("cylinder radius", radius);
    requirePositive("cylinder height", height);
    requireCount("cylinder segments", segments, 3, kMaxSegments);
    Mesh mesh;
    mesh.name = "cylinder";
    const float halfHeight = 0.5f * height;
    // Side: (segments+1) × 2 vertices with radial normals; U around, V up.
    for (int s = 0; s <= segments; ++s) {
        const float u = static_cast<float>(s) / static_cast<float>(segments);
        const float phi = 2.0f * kPi * u;
        const glm::vec3 n{std::sin(phi), 0.0f, std::cos(phi)};
        addVertex(mesh, radius * n + glm::vec3(0.0f, -halfHeight, 0.0f), n, {u, 0.0f});
        addVertex(mesh, radius * n + glm::vec3(0.0f, halfHeight, 0.0f), n, {u, 1.0f});
    }
    for (int s = 0; s < segments; ++s) {
        const auto bottom = static_cast<std::uint32_t>(2 * s);
        addTriangle(mesh, bottom, bottom + 2, bottom + 1);
        addTriangle(mesh, bottom + 1, bottom + 2, bottom + 3);
    }
    // Caps: a centre vertex and a ring with the cap's axial normal; UV is a planar projection.
    for (const float side : {1.0f, -1.0f}) {
        const glm::vec3 n{0.0f, side, 0.0f};
        const std::uint32_t centre = addVertex(mesh, {0.0f, side * halfHeight, 0.0f}, n, {0.5f, 0.5f});
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
            const glm::vec3 p{radius * std::sin(phi), side * halfHeight, radius * std::cos(phi)};
            addVertex(mesh, p, n, {0.5f + 0.5f * std::sin(phi), 0.5f + 0.5f * std::cos(phi)});
        }
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s);
            if (side > 0.0f) {
                addTriangle(mesh, centre, a, a + 1); // CCW seen from +Y
            } else {
                addTriangle(mesh, centre, a + 1, a); // CCW seen from −Y
            }
        }
    }
    return transformed(std::move(mesh), transform);
}

} // namespace eyesim::scene
