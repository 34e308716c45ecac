// Pupil diameter from luminance: Watson & Yellott 2012, "A unified formula for light-adapted pupil
// size", J Vis 12(10):12, Eq. 21 (built on Stanley & Davies 1995, Eq. 10).
#pragma once

namespace eyesim::eye {

// Stanley & Davies 1995: D = 7.75 − 5.75·[(L·a/846)^0.41 / ((L·a/846)^0.41 + 2)] (mm).
[[nodiscard]] double stanleyDaviesPupilMm(double luminanceCdM2, double fieldAreaDeg2);

// Unified formula: F = L·a·M(e), M(1) = 0.1, M(2) = 1; D = D_SD(F, 1) + (y − 28.58)·(0.02132 −
// 0.009562·D_SD(F, 1)). Stated validity: ages 20–83 (not clamped here, as in isetcam).
[[nodiscard]] double watsonYellottPupilMm(double luminanceCdM2, double fieldAreaDeg2, double ageYears, int eyes);

// Area (deg²) of a circular adapting field of the given diameter: π·(d/2)².
[[nodiscard]] double circularFieldAreaDeg2(double fieldDiameterDeg);

} // namespace eyesim::eye
