// builtin:acuity-chart — two logMAR charts at 6 m in a lit room: tumbling E straight ahead and
// Landolt C to the patient's right, both facing the eye.
//
// Layout (Bailey & Lovie 1976; ETDRS, Ferris et al. 1982): rows from +1.0 down to −0.3 logMAR in
// 0.1 steps, five optotypes a row, the gap between optotypes one optotype width, the gap below a
// row the height of the next row's optotypes. Optotype height = 5 MAR = 2·d·tan(5′·10^logMAR/2):
// 8.73 mm at 0.0 logMAR and 6 m. Optotypes are black Unlit geometry on the white Unlit face of
// a light box (as ETDRS charts are back-lit), so contrast is 100 % and the luminance even; the
// optotypes lie exactly at 6 m, the face 1 mm behind them.
//
// Frame: +Y up, the eye at (0, 1.5, 0) looking down −Z, +X the patient's right. Mesh names:
// "optotype E row +0.3 #1" (row logMAR, position 1–5 from the patient's left).
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin.h"
#include "scene/builtin_common.h"
#include "scene/builtin_optotypes.h"
#include "scene/primitives.h"

namespace eyesim::scene {
namespace {

using builtin::EDirection;

constexpr double kDistanceM = 6.0;
constexpr float kEyeHeightM = 1.5f;
constexpr int kRows = 14;            // +1.0 … −0.3
constexpr int kLettersPerRow = 5;
constexpr float kMarginM = 0.06f;    // white border around the optotypes
constexpr float kSideChartDeg = 10.0f; // the Landolt C chart's direction, right of straight ahead

double rowLogMAR(int row) { return 1.0 - 0.1 * row; }

std::string rowLabel(const char* kind, int row, int letter) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "optotype %s row %+.1f #%d", kind, rowLogMAR(row), letter + 1);
    return buf;
}

// Optotype orientations, fixed so renders are reproducible; each row mixes at least three.
constexpr std::array<std::array<int, kLettersPerRow>, kRows> kOrientation{{
    {0, 1, 2, 3, 1}, {2, 0, 3, 1, 0}, {3, 2, 0, 1, 2}, {1, 3, 2, 0, 3}, {0, 2, 1, 3, 2},
    {2, 1, 3, 0, 1}, {3, 0, 1, 2, 0}, {1, 2, 0, 3, 1}, {0, 3, 2, 1, 3}, {2, 3, 0, 1, 0},
    {1, 0, 3, 2, 3}, {3, 1, 0, 2, 1}, {0, 1, 3, 2, 0}, {2, 0, 1, 3, 2},
}};

// Height of the block of rows (optotypes plus the ETDRS row gaps between them).
double rowsHeightM() {
    double h = 0.0;
    for (int r = 0; r < kRows; ++r) {
        h += builtin::optotypeSizeM(rowLogMAR(r), kDistanceM);
        if (r + 1 < kRows) {
            h += builtin::optotypeSizeM(rowLogMAR(r + 1), kDistanceM);
        }
    }
    return h;
}

// One chart: a light box whose face is centred at chartToWorld's origin (local +Z toward the
// eye, optotypes at local z = 0), with kind "E" or "C".
void addChart(Scene& scene, const glm::mat4& chartToWorld, bool landolt, int face, int frame, int ink) {
    const double topSize = builtin::optotypeSizeM(rowLogMAR(0), kDistanceM);
    const auto width = static_cast<float>(9.0 * topSize) + 2.0f * kMarginM; // 5 letters + 4 gaps
    const auto height = static_cast<float>(rowsHeightM()) + 2.0f * kMarginM;
    const char* kind = landolt ? "C" : "E";
    const std::string chart = std::string("chart ") + kind;
    builtin::addMesh(scene, makePlane(width, height, chartToWorld * glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -0.001f})),
            chart + " face", face);
    builtin::addMesh(scene,
            makeBox({width + 0.04f, height + 0.04f, 0.03f},
                    chartToWorld * glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -0.002f - 0.015f})),
            chart + " frame", frame);

    double top = 0.5 * rowsHeightM(); // local y of the current row's top edge
    for (int r = 0; r < kRows; ++r) {
        const double size = builtin::optotypeSizeM(rowLogMAR(r), kDistanceM);
        const double centreY = top - 0.5 * size;
        for (int j = 0; j < kLettersPerRow; ++j) {
            // Centre-to-centre spacing two optotype widths (one width of gap), row centred.
            const double centreX = (j - 2) * 2.0 * size;
            const glm::mat4 at = chartToWorld * glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(centreX),
                                                                                         static_cast<float>(centreY), 0.0f));
            const int o = kOrientation[static_cast<std::size_t>(r)][static_cast<std::size_t>(j)];
            Mesh optotype = landolt ? builtin::makeLandoltC(static_cast<float>(size), 90.0f * static_cast<float>(o) +
                                                                                      (r % 2 == 1 ? 45.0f : 0.0f), at)
                                    : builtin::makeTumblingE(static_cast<float>(size), static_cast<EDirection>(o), at);
            builtin::addMesh(scene, std::move(optotype), rowLabel(kind, r, j), ink);
        }
        top -= size;
        if (r + 1 < kRows) {
            top -= builtin::optotypeSizeM(rowLogMAR(r + 1), kDistanceM); // ETDRS row gap
        }
    }
}

} // namespace

Scene makeAcuityChartScene() {
    Scene scene = builtin::makeSceneLookingAhead("builtin:acuity-chart", kEyeHeightM, kDistanceM);
    const glm::vec3 eye = scene.eye.position;
    scene.background = {glm::vec3(0.02f), glm::vec3(0.02f)}; // closed room: never seen
    scene.ambient = glm::vec3(0.04f);

    const int face = builtin::addMaterial(scene, builtin::unlitMaterial("chart face (light box)", glm::vec3(1.0f)));
    const int ink = builtin::addMaterial(scene, builtin::unlitMaterial("optotype black", glm::vec3(0.0f)));
    const int frame = builtin::addMaterial(scene, builtin::diffuseMaterial("chart frame", glm::vec3(0.08f)));
    builtin::RoomMaterials room;
    room.floor = builtin::addMaterial(scene, builtin::diffuseMaterial("floor", {0.35f, 0.3f, 0.25f}));
    room.walls = builtin::addMaterial(scene, builtin::diffuseMaterial("walls", {0.7f, 0.7f, 0.66f}));
    room.ceiling = builtin::addMaterial(scene, builtin::diffuseMaterial("ceiling", glm::vec3(0.8f)));
    builtin::addRoom(scene, {-3.0f, 0.0f, -6.4f}, {3.0f, 3.0f, 1.5f}, room);

    // Tumbling E straight ahead; Landolt C at kSideChartDeg to the right, also 6 m away and
    // turned to face the eye.
    const auto d = static_cast<float>(kDistanceM);
    addChart(scene, builtin::facingTransform(eye + glm::vec3(0.0f, 0.0f, -d), {0.0f, 0.0f, 1.0f}), false, face, frame, ink);
    const float a = glm::radians(kSideChartDeg);
    const glm::vec3 toSide{std::sin(a), 0.0f, -std::cos(a)};
    addChart(scene, builtin::facingTransform(eye + d * toSide, -toSide), true, face, frame, ink);

    builtin::addCeilingRectLight(scene, {0.0f, 2.99f, -1.0f}, 1.2f, 0.6f, glm::vec3(1.0f, 0.97f, 0.92f), 20.0f,
                                 "ceiling light near");
    builtin::addCeilingRectLight(scene, {0.0f, 2.99f, -4.5f}, 1.2f, 0.6f, glm::vec3(1.0f, 0.97f, 0.92f), 20.0f,
                                 "ceiling light far");
    return scene;
}

} // namespace eyesim::scene
