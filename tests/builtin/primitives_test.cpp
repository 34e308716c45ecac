// Procedural primitives: closed meshes enclose the analytic volume, their surface area matches the
// analytic area, winding and shading normals face outward, UVs and transforms do what primitives.h
// says.
#include "scene/primitives.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "mesh_checks.h"

namespace eyesim::scene {
namespace {

using builtin_test::Bounds;
using builtin_test::expectValidMesh;

constexpr double kPi = std::numbers::pi;

// Signed volume by the divergence theorem: Σ p0·(p1×p2)/6 over triangles; positive exactly when
// the triangles wind counter-clockwise seen from outside.
double signedVolume(const Mesh& mesh) {
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]];
        const glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
        const glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}

double surfaceArea(const Mesh& mesh) {
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]];
        const glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
        const glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

// Every triangle's geometric normal (from its winding) points away from `centre`, and each of its
// vertices' shading normals agrees with it to within `maxAngleDeg`.
void expectOutwardFacing(const Mesh& mesh, const glm::vec3& centre, double maxAngleDeg) {
    const double minCos = std::cos(maxAngleDeg * kPi / 180.0);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]];
        const glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
        const glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
        const glm::dvec3 geometric = glm::normalize(glm::cross(b - a, c - a));
        const glm::dvec3 centroid = (a + b + c) / 3.0;
        ASSERT_GT(glm::dot(geometric, centroid - glm::dvec3(centre)), 0.0) << "triangle " << t / 3 << " faces inward";
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 shading = mesh.normals[mesh.indices[t + static_cast<std::size_t>(k)]];
            ASSERT_GT(glm::dot(shading, geometric), minCos) << "triangle " << t / 3 << " vertex " << k;
        }
    }
}

TEST(Primitives, PlaneIsCentredFacesPlusZAndMapsUvFromBottomLeft) {
    const Mesh plane = makePlane(2.0f, 1.0f);
    expectValidMesh(plane);
    ASSERT_EQ(plane.indices.size(), 6u);
    EXPECT_NEAR(surfaceArea(plane), 2.0, 1e-6);
    const Bounds b = builtin_test::boundsOf(plane);
    EXPECT_FLOAT_EQ(b.min.x, -1.0f);
    EXPECT_FLOAT_EQ(b.max.x, 1.0f);
    EXPECT_FLOAT_EQ(b.min.y, -0.5f);
    EXPECT_FLOAT_EQ(b.max.y, 0.5f);
    for (std::size_t i = 0; i < plane.positions.size(); ++i) {
        EXPECT_EQ(plane.normals[i], glm::vec3(0, 0, 1));
        // u = (x + w/2) / w, v = (y + h/2) / h.
        EXPECT_FLOAT_EQ(plane.uvs[i].x, (plane.positions[i].x + 1.0f) / 2.0f);
        EXPECT_FLOAT_EQ(plane.uvs[i].y, plane.positions[i].y + 0.5f);
    }
    // Winding agrees with +Z.
    const glm::vec3 g = glm::cross(plane.positions[plane.indices[1]] - plane.positions[plane.indices[0]],
                                   plane.positions[plane.indices[2]] - plane.positions[plane.indices[0]]);
    EXPECT_GT(g.z, 0.0f);
}

TEST(Primitives, BoxIsClosedWithExactVolumeAreaAndOutwardNormals) {
    const glm::vec3 size{0.3f, 0.5f, 0.7f};
    const Mesh box = makeBox(size);
    expectValidMesh(box);
    EXPECT_EQ(box.indices.size(), 36u);
    EXPECT_NEAR(signedVolume(box), 0.3 * 0.5 * 0.7, 1e-6);
    EXPECT_NEAR(surfaceArea(box), 2.0 * (0.3 * 0.5 + 0.5 * 0.7 + 0.7 * 0.3), 1e-6);
    expectOutwardFacing(box, glm::vec3(0.0f), 1e-3);
    // Every face normal is one of the six axis directions.
    for (const glm::vec3& n : box.normals) {
        EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-6f);
    }
}

TEST(Primitives, SphereAreaAndVolumeApproachTheAnalyticValuesAt48x24) {
    const float r = 0.25f;
    const Mesh sphere = makeSphere(r, 48, 24);
    expectValidMesh(sphere);
    // 48 segments × 24 rings, minus one degenerate triangle per segment at each pole.
    EXPECT_EQ(sphere.indices.size() / 3, static_cast<std::size_t>(48 * 24 * 2 - 2 * 48));
    const double area = 4.0 * kPi * r * r;
    const double volume = 4.0 / 3.0 * kPi * r * r * r;
    EXPECT_NEAR(surfaceArea(sphere) / area, 1.0, 0.01);
    EXPECT_NEAR(signedVolume(sphere) / volume, 1.0, 0.015);
    // The inscribed polyhedron is smaller than the sphere, never larger.
    EXPECT_LT(surfaceArea(sphere), area);
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(sphere.positions[i]), r, 1e-6f);
        EXPECT_NEAR(glm::dot(sphere.normals[i], sphere.positions[i] / r), 1.0f, 1e-5f);
    }
    // Shading normals are radial; a 48×24 facet is within ~8° of its vertices' normals.
    expectOutwardFacing(sphere, glm::vec3(0.0f), 8.0);
}

TEST(Primitives, CylinderIsClosedAlongPlusYWithOutwardNormals) {
    const float r = 0.1f;
    const float h = 0.4f;
    const Mesh cylinder = makeCylinder(r, h, 64);
    expectValidMesh(cylinder);
    const double volume = kPi * r * r * h;
    const double area = 2.0 * kPi * r * h + 2.0 * kPi * r * r;
    EXPECT_NEAR(signedVolume(cylinder) / volume, 1.0, 0.01);
    EXPECT_NEAR(surfaceArea(cylinder) / area, 1.0, 0.01);
    const Bounds b = builtin_test::boundsOf(cylinder);
    EXPECT_NEAR(b.min.y, -0.2f, 1e-6f);
    EXPECT_NEAR(b.max.y, 0.2f, 1e-6f);
    EXPECT_NEAR(b.max.x, r, 1e-6f);
    expectOutwardFacing(cylinder, glm::vec3(0.0f), 4.0);
}

TEST(Primitives, TransformMovesPositionsAndNormals) {
    const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)),
                                    static_cast<float>(kPi / 2), glm::vec3(0, 1, 0));
    const Mesh plane = makePlane(1.0f, 1.0f, m);
    // +Z rotated 90° about +Y is +X; the centre lands on the translation.
    for (const glm::vec3& n : plane.normals) {
        EXPECT_NEAR(n.x, 1.0f, 1e-6f);
        EXPECT_NEAR(n.z, 0.0f, 1e-6f);
    }
    const Bounds b = builtin_test::boundsOf(plane);
    EXPECT_NEAR(0.5f * (b.min.x + b.max.x), 1.0f, 1e-6f);
    EXPECT_NEAR(0.5f * (b.min.y + b.max.y), 2.0f, 1e-6f);
    EXPECT_NEAR(0.5f * (b.min.z + b.max.z), 3.0f, 1e-6f);

    // A non-uniform scale: the volume scales by the determinant, and the normals are those of the
    // ellipsoid x² + y²/16 + z² = 1 (its gradient (x, y/16, z), normalised), not the scaled radii.
    const Mesh unit = makeSphere(1.0f, 16, 8);
    const Mesh ellipsoid = makeSphere(1.0f, 16, 8, glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 4.0f, 1.0f)));
    expectValidMesh(ellipsoid);
    EXPECT_NEAR(signedVolume(ellipsoid), 4.0 * signedVolume(unit), 1e-5);
    for (std::size_t i = 0; i < ellipsoid.positions.size(); ++i) {
        const glm::vec3 p = ellipsoid.positions[i];
        const glm::vec3 expected = glm::normalize(glm::vec3(p.x, p.y / 16.0f, p.z));
        EXPECT_NEAR(glm::dot(ellipsoid.normals[i], expected), 1.0f, 1e-5f) << "vertex " << i;
    }
}

TEST(Primitives, MirroringTransformKeepsTheMeshOutwardFacing) {
    const Mesh box = makeBox(glm::vec3(1.0f, 2.0f, 3.0f), glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)));
    expectValidMesh(box);
    EXPECT_NEAR(signedVolume(box), 6.0, 1e-5);
    expectOutwardFacing(box, glm::vec3(0.0f), 1e-3);
}

TEST(Primitives, RejectsNonPositiveSizesAndAbsurdCounts) {
    EXPECT_THROW(makePlane(0.0f, 1.0f), InputError);
    EXPECT_THROW(makeBox(glm::vec3(1.0f, -1.0f, 1.0f)), InputError);
    EXPECT_THROW(makeSphere(std::nanf("")), InputError);
    EXPECT_THROW(makeSphere(1.0f, 2, 24), InputError);
    EXPECT_THROW(makeSphere(1.0f, 48, 1'000'000), InputError);
    EXPECT_THROW(makeCylinder(1.0f, 1.0f, 2), InputError);
    try {
        makeSphere(1.0f, 100000, 24);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("segments"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("100000"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace eyesim::scene
