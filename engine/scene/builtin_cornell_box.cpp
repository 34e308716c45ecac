// builtin:cornell-box — the Cornell box as measured by the Cornell University Program of Computer
// Graphics (https://www.graphics.cornell.edu/online/box/data.html), for renderer validation.
//
// Geometry: the published vertices, in mm there, converted to metres here, unchanged otherwise
// (the real box is not a perfect cube, so neither is this one). Axes as published: +Y up, the
// camera at (278, 273, −800) mm looking along +Z with up +Y. That frame is already right-handed
// and our EyePose is position/lookAt/up in a right-handed world, so nothing is mirrored: the
// viewer's right is −X, where the green wall (x = 0) stands, and the red wall (x ≈ 556 mm) is on
// the left, as in the published photographs and images. The published camera has a 35 mm lens on
// 25 mm film (39.3° field); the eye's field is the renderer's choice.
//
// Materials: RGB stand-ins for the measured spectra, the values common to RGB renderers (white
// 0.73, red (0.65, 0.05, 0.05), green (0.12, 0.45, 0.15)); the light is a rectangular area light
// over the published light opening (130 × 105 mm at y = 548.8 mm), 0.2 mm below the ceiling, with
// a visible Unlit fixture quad between it and the ceiling. Whitted shading has no interreflection,
// so an ambient term stands in for it.
#include <array>
#include <cstdint>
#include <utility>

#include <glm/glm.hpp>

#include "scene/builtin.h"
#include "scene/builtin_common.h"

namespace eyesim::scene {
namespace {

constexpr float kMetresPerMm = 0.001f;
using Quad = std::array<glm::vec3, 4>; // mm, as published

// Floor, ceiling, back wall, right (green) wall, left (red) wall.
constexpr Quad kFloor{{{552.8f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 559.2f}, {549.6f, 0.0f, 559.2f}}};
constexpr Quad kCeiling{{{556.0f, 548.8f, 0.0f}, {556.0f, 548.8f, 559.2f}, {0.0f, 548.8f, 559.2f}, {0.0f, 548.8f, 0.0f}}};
constexpr Quad kBackWall{{{549.6f, 0.0f, 559.2f}, {0.0f, 0.0f, 559.2f}, {0.0f, 548.8f, 559.2f}, {556.0f, 548.8f, 559.2f}}};
constexpr Quad kGreenWall{{{0.0f, 0.0f, 559.2f}, {0.0f, 0.0f, 0.0f}, {0.0f, 548.8f, 0.0f}, {0.0f, 548.8f, 559.2f}}};
constexpr Quad kRedWall{{{552.8f, 0.0f, 0.0f}, {549.6f, 0.0f, 559.2f}, {556.0f, 548.8f, 559.2f}, {556.0f, 548.8f, 0.0f}}};
constexpr Quad kLight{{{343.0f, 548.8f, 227.0f}, {343.0f, 548.8f, 332.0f}, {213.0f, 548.8f, 332.0f}, {213.0f, 548.8f, 227.0f}}};

constexpr std::array<Quad, 5> kShortBlock{{
    {{{130.0f, 165.0f, 65.0f}, {82.0f, 165.0f, 225.0f}, {240.0f, 165.0f, 272.0f}, {290.0f, 165.0f, 114.0f}}},
    {{{290.0f, 0.0f, 114.0f}, {290.0f, 165.0f, 114.0f}, {240.0f, 165.0f, 272.0f}, {240.0f, 0.0f, 272.0f}}},
    {{{130.0f, 0.0f, 65.0f}, {130.0f, 165.0f, 65.0f}, {290.0f, 165.0f, 114.0f}, {290.0f, 0.0f, 114.0f}}},
    {{{82.0f, 0.0f, 225.0f}, {82.0f, 165.0f, 225.0f}, {130.0f, 165.0f, 65.0f}, {130.0f, 0.0f, 65.0f}}},
    {{{240.0f, 0.0f, 272.0f}, {240.0f, 165.0f, 272.0f}, {82.0f, 165.0f, 225.0f}, {82.0f, 0.0f, 225.0f}}},
}};
constexpr std::array<Quad, 5> kTallBlock{{
    {{{423.0f, 330.0f, 247.0f}, {265.0f, 330.0f, 296.0f}, {314.0f, 330.0f, 456.0f}, {472.0f, 330.0f, 406.0f}}},
    {{{423.0f, 0.0f, 247.0f}, {423.0f, 330.0f, 247.0f}, {472.0f, 330.0f, 406.0f}, {472.0f, 0.0f, 406.0f}}},
    {{{472.0f, 0.0f, 406.0f}, {472.0f, 330.0f, 406.0f}, {314.0f, 330.0f, 456.0f}, {314.0f, 0.0f, 456.0f}}},
    {{{314.0f, 0.0f, 456.0f}, {314.0f, 330.0f, 456.0f}, {265.0f, 330.0f, 296.0f}, {265.0f, 0.0f, 296.0f}}},
    {{{265.0f, 0.0f, 296.0f}, {265.0f, 330.0f, 296.0f}, {423.0f, 330.0f, 247.0f}, {423.0f, 0.0f, 247.0f}}},
}};

// Appends a quad (in mm) as two flat-shaded triangles (p0 p1 p2, p0 p2 p3) whose normals point
// toward `referenceMm` (walls: the box interior) or away from it (blocks: their own centre).
void appendQuad(Mesh& mesh, const Quad& q, const glm::vec3& referenceMm, bool facingReference) {
    const glm::vec2 uv[4] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
    for (const std::array<int, 3> tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        const glm::vec3 a = q[static_cast<std::size_t>(tri[0])];
        const glm::vec3 b = q[static_cast<std::size_t>(tri[1])];
        const glm::vec3 c = q[static_cast<std::size_t>(tri[2])];
        glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        const bool pointsToReference = glm::dot(n, referenceMm - (a + b + c) / 3.0f) > 0.0f;
        std::array<int, 3> order = tri;
        if (pointsToReference != facingReference) {
            n = -n;
            std::swap(order[1], order[2]);
        }
        for (const int k : order) {
            mesh.positions.push_back(q[static_cast<std::size_t>(k)] * kMetresPerMm);
            mesh.normals.push_back(n);
            mesh.uvs.push_back(uv[k]);
        }
        const auto base = static_cast<std::uint32_t>(mesh.positions.size() - 3);
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
    }
}

Mesh quadMesh(const Quad& q, const glm::vec3& referenceMm, bool facingReference) {
    Mesh m;
    appendQuad(m, q, referenceMm, facingReference);
    return m;
}

Mesh blockMesh(const std::array<Quad, 5>& faces) {
    glm::vec3 centre(0.0f);
    for (const Quad& q : faces) {
        for (const glm::vec3& p : q) {
            centre += p / 20.0f;
        }
    }
    Mesh m;
    for (const Quad& q : faces) {
        appendQuad(m, q, centre, false);
    }
    return m;
}

} // namespace

Scene makeCornellBoxScene() {
    Scene scene;
    scene.name = "builtin:cornell-box";
    scene.eye.position = glm::vec3(278.0f, 273.0f, -800.0f) * kMetresPerMm;
    scene.eye.lookAt = glm::vec3(278.0f, 273.0f, 0.0f) * kMetresPerMm;
    scene.eye.up = {0.0f, 1.0f, 0.0f};
    scene.fixationDistanceM = (800.0 + 279.6) / 1000.0; // to the middle of the box's depth
    scene.background = {glm::vec3(0.0f), glm::vec3(0.0f)};
    scene.ambient = glm::vec3(0.08f);

    const int white = builtin::addMaterial(scene, builtin::diffuseMaterial("white", glm::vec3(0.73f)));
    const int red = builtin::addMaterial(scene, builtin::diffuseMaterial("red", {0.65f, 0.05f, 0.05f}));
    const int green = builtin::addMaterial(scene, builtin::diffuseMaterial("green", {0.12f, 0.45f, 0.15f}));
    const glm::vec3 lightColour{1.0f, 0.85f, 0.43f};
    const int fixture = builtin::addMaterial(scene, builtin::unlitMaterial("light", lightColour));

    const glm::vec3 interior{278.0f, 274.4f, 279.6f};
    builtin::addMesh(scene, quadMesh(kFloor, interior, true), "floor", white);
    builtin::addMesh(scene, quadMesh(kCeiling, interior, true), "ceiling", white);
    builtin::addMesh(scene, quadMesh(kBackWall, interior, true), "back wall", white);
    builtin::addMesh(scene, quadMesh(kGreenWall, interior, true), "right wall (green)", green);
    builtin::addMesh(scene, quadMesh(kRedWall, interior, true), "left wall (red)", red);
    builtin::addMesh(scene, blockMesh(kShortBlock), "short block", white);
    builtin::addMesh(scene, blockMesh(kTallBlock), "tall block", white);

    // The fixture 0.1 mm below the ceiling, the emitting rectangle 0.1 mm below the fixture.
    Quad fixtureQuad = kLight;
    for (glm::vec3& p : fixtureQuad) {
        p.y -= 0.1f;
    }
    builtin::addMesh(scene, quadMesh(fixtureQuad, interior, true), "light", fixture);
    Light light;
    light.kind = LightKind::Rect;
    light.position = glm::vec3(343.0f, 548.6f, 227.0f) * kMetresPerMm;
    light.edgeU = glm::vec3(0.0f, 0.0f, 105.0f) * kMetresPerMm; // edgeU × edgeV points down, into the box
    light.edgeV = glm::vec3(-130.0f, 0.0f, 0.0f) * kMetresPerMm;
    light.direction = {0.0f, -1.0f, 0.0f};
    light.color = lightColour;
    light.intensity = 40.0f;
    scene.lights.push_back(light);
    return scene;
}

} // namespace eyesim::scene
