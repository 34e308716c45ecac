// builtin:clock-dial — the astigmatic fan ("clock dial") at 6 m, facing the eye.
//
// Twelve pairs of parallel black bars, one pair along each clock hour, at 30° steps, with the
// hour numerals 1–12 outside them, on the white face of a light box (Unlit, like the acuity
// chart). Each bar is 6′ wide (10.5 mm at 6 m) with a 6′ gap between the two bars of a pair, and
// runs radially from 0.12 m to 0.48 m from the centre.
//
// Orientation, as the PATIENT sees the dial: 12 o'clock is world +Y (up), 3 o'clock world +X (the
// patient's right), so hour h points along (sin 30h°, cos 30h°) in world (x, y) — clockwise seen
// from the eye, which sits at (0, 1.5, 0) looking down −Z at the dial centre (0, 1.5, −6). With
// this dial the clinic's rule of 30 reads: for pl −2.00 × θ looking far, the clearest (blackest)
// pair is at clock hour θ/30 (× 180 → the 12–6 pairs, × 90 → 3–9, × 30 → 1–7).
//
// Mesh names: "clock bar h3 a", "clock bar h3 b" (the two bars of hour 3), "clock numeral 3".
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin.h"
#include "scene/builtin_common.h"
#include "scene/builtin_text.h"
#include "scene/primitives.h"

namespace eyesim::scene {
namespace {

constexpr double kDistanceM = 6.0;
constexpr float kEyeHeightM = 1.5f;
constexpr double kBarArcmin = 6.0;   // bar width and the gap inside a pair
constexpr float kInnerRadiusM = 0.12f;
constexpr float kOuterRadiusM = 0.48f;
constexpr float kNumeralRadiusM = 0.57f;
constexpr double kNumeralHeightM = 0.05;  // digit height
constexpr float kFaceSizeM = 1.30f;

} // namespace

Scene makeClockDialScene() {
    Scene scene = builtin::makeSceneLookingAhead("builtin:clock-dial", kEyeHeightM, kDistanceM);
    const glm::vec3 eye = scene.eye.position;
    const auto d = static_cast<float>(kDistanceM);
    scene.background = {glm::vec3(0.02f), glm::vec3(0.02f)};
    scene.ambient = glm::vec3(0.04f);

    const int face = builtin::addMaterial(scene, builtin::unlitMaterial("dial face (light box)", glm::vec3(1.0f)));
    const int ink = builtin::addMaterial(scene, builtin::unlitMaterial("dial black", glm::vec3(0.0f)));
    const int frame = builtin::addMaterial(scene, builtin::diffuseMaterial("dial frame", glm::vec3(0.08f)));
    builtin::RoomMaterials room;
    room.floor = builtin::addMaterial(scene, builtin::diffuseMaterial("floor", {0.35f, 0.3f, 0.25f}));
    room.walls = builtin::addMaterial(scene, builtin::diffuseMaterial("walls", {0.7f, 0.7f, 0.66f}));
    room.ceiling = builtin::addMaterial(scene, builtin::diffuseMaterial("ceiling", glm::vec3(0.8f)));
    builtin::addRoom(scene, {-3.0f, 0.0f, -6.4f}, {3.0f, 3.0f, 1.5f}, room);
    builtin::addCeilingRectLight(scene, {0.0f, 2.99f, -1.0f}, 1.2f, 0.6f, glm::vec3(1.0f, 0.97f, 0.92f), 20.0f,
                                 "ceiling light near");
    builtin::addCeilingRectLight(scene, {0.0f, 2.99f, -4.5f}, 1.2f, 0.6f, glm::vec3(1.0f, 0.97f, 0.92f), 20.0f,
                                 "ceiling light far");

    // The dial's frame: origin at its centre, +Z toward the eye; bars and numerals at z = 0.
    const glm::vec3 centre = eye + glm::vec3(0.0f, 0.0f, -d);
    const glm::mat4 dial = glm::translate(glm::mat4(1.0f), centre);
    builtin::addMesh(scene, makePlane(kFaceSizeM, kFaceSizeM, dial * glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -0.001f})),
                     "dial face", face);
    builtin::addMesh(scene,
                     makeBox({kFaceSizeM + 0.04f, kFaceSizeM + 0.04f, 0.03f},
                             dial * glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -0.002f - 0.015f})),
                     "dial frame", frame);

    const auto bar = static_cast<float>(builtin::subtendedSizeM(kBarArcmin, kDistanceM));
    const float length = kOuterRadiusM - kInnerRadiusM;
    const float midRadius = 0.5f * (kInnerRadiusM + kOuterRadiusM);
    for (int hour = 1; hour <= 12; ++hour) {
        const float theta = glm::radians(30.0f * static_cast<float>(hour)); // clockwise from +Y
        const glm::vec3 along{std::sin(theta), std::cos(theta), 0.0f};
        const glm::vec3 across{std::cos(theta), -std::sin(theta), 0.0f};
        // makePlane's height runs along local +Y; a rotation by −θ about +Z takes it to `along`.
        const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), -theta, glm::vec3(0.0f, 0.0f, 1.0f));
        for (const int side : {-1, 1}) {
            const glm::vec3 at = midRadius * along + (static_cast<float>(side) * bar) * across; // centre ±(bar + gap)/2
            builtin::addMesh(scene, makePlane(bar, length, dial * glm::translate(glm::mat4(1.0f), at) * turn),
                             "clock bar h" + std::to_string(hour) + (side < 0 ? " a" : " b"), ink);
        }
    }

    // Numerals, each centred on its hour's direction.
    const builtin::Font font(builtin::kDejaVuSansPath);
    const double xHeightM = kNumeralHeightM * font.xHeightEm() / font.capHeightEm(); // digits are cap height
    const double texelsPerM = 3.0 / (kDistanceM * std::tan(builtin::kRadPerArcmin));
    std::vector<builtin::TextLine> numerals;
    for (int hour = 1; hour <= 12; ++hour) {
        numerals.push_back({std::to_string(hour), xHeightM, texelsPerM});
    }
    builtin::TextAtlas atlas = builtin::buildTextAtlas(font, numerals, "clock-dial numerals (DejaVu Sans)");
    scene.textures.push_back(std::move(atlas.texture));
    Material print = builtin::unlitMaterial("dial numerals", glm::vec3(1.0f));
    print.texture = static_cast<int>(scene.textures.size() - 1);
    const int printMaterial = builtin::addMaterial(scene, print);
    for (int hour = 1; hour <= 12; ++hour) {
        const float theta = glm::radians(30.0f * static_cast<float>(hour));
        const glm::vec3 at = kNumeralRadiusM * glm::vec3(std::sin(theta), std::cos(theta), 0.0f);
        const builtin::TextLineLayout& line = atlas.lines[static_cast<std::size_t>(hour - 1)];
        // Line origin = left end of the baseline; shift so the numeral's box centre lands on `at`.
        const glm::vec3 origin = at - glm::vec3(static_cast<float>(0.5 * line.advanceM), static_cast<float>(0.5 * kNumeralHeightM), 0.0f);
        builtin::addMesh(scene, builtin::makeTextLineMesh(line, dial * glm::translate(glm::mat4(1.0f), origin + glm::vec3(0, 0, 0.0005f))),
                         "clock numeral " + std::to_string(hour), printMaterial);
    }
    return scene;
}

} // namespace eyesim::scene
