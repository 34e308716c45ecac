#include "eye/accommodation.h"

#include <algorithm>

namespace eyesim::eye {

double hofstetterAmplitudeD(double ageYears, HofstetterCurve curve) {
    // Hofstetter 1950, fitted to Duane 1922 and Donders 1864.
    double aa = 0.0;
    switch (curve) {
    case HofstetterCurve::Minimum: aa = 15.0 - 0.25 * ageYears; break;
    case HofstetterCurve::Average: aa = 18.5 - 0.30 * ageYears; break;
    case HofstetterCurve::Maximum: aa = 25.0 - 0.40 * ageYears; break;
    }
    return std::max(aa, 0.0);
}

double accommodationForVergenceD(double eyeVergenceD, double sphericalEquivalentD, double amplitudeD) {
    return std::clamp(sphericalEquivalentD - eyeVergenceD, 0.0, std::max(amplitudeD, 0.0));
}

} // namespace eyesim::eye
