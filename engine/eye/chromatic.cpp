#include "eye/chromatic.h"

namespace eyesim::eye {

double chromaticDifferenceD(double lambda1Nm, double lambda2Nm) {
    constexpr double q = 0.63346; // D·µm
    constexpr double c = 0.2141;  // µm
    return q / (lambda1Nm * 1e-3 - c) - q / (lambda2Nm * 1e-3 - c);
}

std::vector<LcaBand> lcaBands(bool enabled) {
    if (!enabled) return {LcaBand{}};
    const double wavelengths[3] = {611.0, 549.0, 464.0};
    std::vector<LcaBand> bands;
    for (int i = 0; i < 3; ++i) {
        LcaBand b;
        b.wavelengthNm = wavelengths[i];
        b.refractiveErrorD = chromaticDifferenceD(kLcaReferenceNm, wavelengths[i]);
        b.rgbWeight = glm::dvec3(0.0);
        b.rgbWeight[i] = 1.0;
        bands.push_back(b);
    }
    return bands;
}

} // namespace eyesim::eye
