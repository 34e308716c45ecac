#include "eye/pupil.h"

#include <cmath>

namespace eyesim::eye {

double stanleyDaviesPupilMm(double luminanceCdM2, double fieldAreaDeg2) {
    const double x = std::pow(luminanceCdM2 * fieldAreaDeg2 / 846.0, 0.41);
    return 7.75 - 5.75 * (x / (x + 2.0));
}

double watsonYellottPupilMm(double luminanceCdM2, double fieldAreaDeg2, double ageYears, int eyes) {
    constexpr double kReferenceAgeYears = 28.58;
    const double monocularFactor = eyes >= 2 ? 1.0 : 0.1;
    const double f = luminanceCdM2 * fieldAreaDeg2 * monocularFactor;
    const double dsd = stanleyDaviesPupilMm(f, 1.0);
    return dsd + (ageYears - kReferenceAgeYears) * (0.02132 - 0.009562 * dsd);
}

double circularFieldAreaDeg2(double fieldDiameterDeg) {
    return M_PI * 0.25 * fieldDiameterDeg * fieldDiameterDeg;
}

} // namespace eyesim::eye
