#include "eye/power_matrix.h"

#include <cmath>

namespace eyesim::eye {

Mat2 powerMatrixTabo(const PowerVector& pv) {
    // Column-major: columns (M + J0, J45) and (J45, M − J0).
    return Mat2(pv.M + pv.J0, pv.J45, pv.J45, pv.M - pv.J0);
}

Mat2 powerMatrixTabo(const Prescription& rx) {
    return powerMatrixTabo(powerVector(rx));
}

PowerVector powerVectorFromTabo(const Mat2& m) {
    return {0.5 * (m[0][0] + m[1][1]), 0.5 * (m[0][0] - m[1][1]), 0.5 * (m[0][1] + m[1][0])};
}

Mat2 mirrorTaboEye(const Mat2& m) {
    return Mat2(m[0][0], -m[0][1], -m[1][0], m[1][1]);
}

Mat2 powerMatrixEye(const Prescription& rx) {
    return mirrorTaboEye(powerMatrixTabo(rx));
}

Meridians principalMeridians(const Mat2& m) {
    const double mean = 0.5 * (m[0][0] + m[1][1]);
    const double j0 = 0.5 * (m[0][0] - m[1][1]);
    const double j45 = 0.5 * (m[0][1] + m[1][0]);
    const double r = std::hypot(j0, j45);
    double angle = 0.5 * std::atan2(j45, j0) * (180.0 / M_PI); // eigenvector of mean + r
    if (angle < 0.0) angle += 180.0;
    if (angle >= 180.0) angle -= 180.0;
    return {mean - r, mean + r, angle};
}

} // namespace eyesim::eye
