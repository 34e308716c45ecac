// Optotypes as exact geometry (flat quads, normal +Z, in the local XY plane centred at the
// origin, then moved by `transform`), so their size holds at any render resolution.
//
// Both are drawn on a 5 × 5 stroke grid (ISO 8596 / ETDRS): the optotype is `sizeM` tall and
// wide, one stroke is sizeM / 5, and at the 0.0 logMAR size a stroke subtends 1′.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace eyesim::scene::builtin {

// The way a tumbling E's three arms point (its open side), as seen from +Z.
enum class EDirection { Right, Up, Left, Down };

// Tumbling E: a one-stroke spine on the closed side and three four-stroke arms, with one-stroke
// gaps between the arms.
[[nodiscard]] Mesh makeTumblingE(float sizeM, EDirection direction, const glm::mat4& transform);

// Landolt C: outer diameter sizeM (5 strokes), ring width one stroke, and a gap with parallel
// sides one stroke wide, opening at `gapAngleDeg` counter-clockwise from +X seen from +Z
// (0 = right, 90 = up). The ring is polygonal, with a vertex every 5.625° (at every multiple of
// 45° included) on the outer edge, so the outer bounds are exact for gaps at multiples of 45°.
[[nodiscard]] Mesh makeLandoltC(float sizeM, float gapAngleDeg, const glm::mat4& transform);

// Optotype size for a logMAR value at a viewing distance: the letter is 5 MAR tall, MAR =
// 10^logMAR arcminutes, so height = 2·d·tan(5′·10^logMAR / 2) (8.73 mm at 0.0 logMAR, 6 m).
[[nodiscard]] double optotypeSizeM(double logMAR, double distanceM);

} // namespace eyesim::scene::builtin
