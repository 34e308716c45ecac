// Structural checks shared by the primitive and built-in scene tests: attribute counts, finite
// values, unit normals, indices in range, and world bounds.
#pragma once

#include <cmath>
#include <limits>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scene/scene.h"

namespace eyesim::builtin_test {

using scene::Mesh;

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};
    [[nodiscard]] glm::vec3 size() const { return max - min; }
    [[nodiscard]] glm::vec3 centre() const { return 0.5f * (min + max); }
};

inline Bounds boundsOf(const Mesh& mesh) {
    Bounds b;
    for (const glm::vec3& p : mesh.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

inline bool isFinite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Positions, normals (unit length) and UVs one per vertex, all finite; whole triangles; every
// index in range; no zero-area triangle.
inline void expectValidMesh(const Mesh& mesh) {
    SCOPED_TRACE("mesh " + mesh.name);
    ASSERT_FALSE(mesh.positions.empty());
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_TRUE(mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_FALSE(mesh.indices.empty());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        ASSERT_TRUE(isFinite(mesh.positions[i])) << "position " << i;
        ASSERT_TRUE(isFinite(mesh.normals[i])) << "normal " << i;
        ASSERT_NEAR(glm::length(mesh.normals[i]), 1.0f, 1e-5f) << "normal " << i;
    }
    for (std::size_t i = 0; i < mesh.uvs.size(); ++i) {
        ASSERT_TRUE(std::isfinite(mesh.uvs[i].x) && std::isfinite(mesh.uvs[i].y)) << "uv " << i;
    }
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        for (std::size_t k = 0; k < 3; ++k) {
            ASSERT_LT(mesh.indices[t + k], mesh.positions.size()) << "index " << t + k;
        }
        const glm::vec3 a = mesh.positions[mesh.indices[t]];
        const glm::vec3 b = mesh.positions[mesh.indices[t + 1]];
        const glm::vec3 c = mesh.positions[mesh.indices[t + 2]];
        ASSERT_GT(glm::length(glm::cross(b - a, c - a)), 0.0f) << "degenerate triangle " << t / 3;
    }
}

} // namespace eyesim::builtin_test
