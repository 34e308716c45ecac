// Tumbling E and Landolt C as geometry.
#include "scene/builtin_optotypes.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin_common.h"
#include "scene/mesh_utils.h"
#include "scene/primitives.h"

namespace eyesim::scene::builtin {

double optotypeSizeM(double logMAR, double distanceM) {
    return subtendedSizeM(5.0 * std::pow(10.0, logMAR), distanceM);
}

Mesh makeTumblingE(float sizeM, EDirection direction, const glm::mat4& transform) {
    const float s = sizeM / 5.0f; // one stroke
    // Quarter turns counter-clockwise from the arms-right E.
    const float quarterTurns = direction == EDirection::Right ? 0.0f
                               : direction == EDirection::Up  ? 1.0f
                               : direction == EDirection::Left ? 2.0f
                                                               : 3.0f;
    const glm::mat4 toWorld = transform * glm::rotate(glm::mat4(1.0f), quarterTurns * 0.5f * std::numbers::pi_v<float>,
                                                      glm::vec3(0.0f, 0.0f, 1.0f));
    // In stroke units, x, y ∈ [−2.5, 2.5]: the spine is column −2.5…−1.5, the arms span
    // −1.5…2.5 at rows 1.5…2.5, −0.5…0.5 and −2.5…−1.5. No two quads overlap.
    struct Rect {
        float x0, y0, x1, y1;
    };
    const Rect rects[] = {{-2.5f, -2.5f, -1.5f, 2.5f}, {-1.5f, 1.5f, 2.5f, 2.5f}, {-1.5f, -0.5f, 2.5f, 0.5f},
                          {-1.5f, -2.5f, 2.5f, -1.5f}};
    Mesh e;
    for (const Rect& r : rects) {
        const glm::vec3 centre{0.5f * (r.x0 + r.x1) * s, 0.5f * (r.y0 + r.y1) * s, 0.0f};
        appendMesh(e, makePlane((r.x1 - r.x0) * s, (r.y1 - r.y0) * s, toWorld * glm::translate(glm::mat4(1.0f), centre)));
    }
    return e;
}

Mesh makeLandoltC(float sizeM, float gapAngleDeg, const glm::mat4& transform) {
    const double stroke = sizeM / 5.0;
    const double outer = 2.5 * stroke;
    const double inner = 1.5 * stroke;
    const double halfGap = 0.5 * stroke;
    const double twoPi = 2.0 * std::numbers::pi;
    // Built with the gap toward +X: the gap's sides are the lines y = ±halfGap, met by the outer
    // edge at ±asin(halfGap/outer) and by the inner edge at ±asin(halfGap/inner).
    const double outerStart = std::asin(halfGap / outer);
    const double innerStart = std::asin(halfGap / inner);
    const double step = twoPi / 64.0;
    std::vector<double> outerAngles{outerStart};
    for (int k = 1; k < 64; ++k) {
        const double a = step * k;
        if (a > outerStart + 1e-9 && a < twoPi - outerStart - 1e-9) {
            outerAngles.push_back(a);
        }
    }
    outerAngles.push_back(twoPi - outerStart);

    Mesh c;
    const glm::vec3 normal{0.0f, 0.0f, 1.0f};
    auto vertex = [&](double radius, double angle) {
        const glm::vec3 p{static_cast<float>(radius * std::cos(angle)), static_cast<float>(radius * std::sin(angle)), 0.0f};
        c.positions.push_back(p);
        c.normals.push_back(normal);
        c.uvs.emplace_back(p.x / sizeM + 0.5f, p.y / sizeM + 0.5f);
    };
    for (const double a : outerAngles) {
        // The inner edge runs over its own, wider, arc in step with the outer one.
        const double t = (a - outerStart) / (twoPi - 2.0 * outerStart);
        vertex(outer, a);
        vertex(inner, innerStart + t * (twoPi - 2.0 * innerStart));
    }
    for (std::uint32_t k = 0; k + 1 < outerAngles.size(); ++k) {
        const std::uint32_t o0 = 2 * k;
        const std::uint32_t i0 = o0 + 1;
        const std::uint32_t o1 = o0 + 2;
        const std::uint32_t i1 = o0 + 3;
        // Counter-clockwise seen from +Z.
        c.indices.insert(c.indices.end(), {o0, o1, i0, i0, o1, i1});
    }
    transformMesh(c, transform * glm::rotate(glm::mat4(1.0f), glm::radians(gapAngleDeg), glm::vec3(0.0f, 0.0f, 1.0f)));
    return c;
}

} // namespace eyesim::scene::builtin
