// Test-side helpers: the IEC 61966-2-1 sRGB curve in double precision (written out here, apart
// from the float copy in glsl/shared/colour.h that the tests check) and matrix comparisons.
#pragma once

#include <cmath>
#include <string>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace eyesim::test {

inline double srgbDecode(double c) { return c < 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
inline double srgbEncode(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
inline glm::dvec3 srgbDecode(glm::dvec3 c) { return {srgbDecode(c.x), srgbDecode(c.y), srgbDecode(c.z)}; }
inline glm::dvec3 srgbEncode(glm::dvec3 c) { return {srgbEncode(c.x), srgbEncode(c.y), srgbEncode(c.z)}; }
inline glm::dvec3 srgb8Decode(int r, int g, int b) {
    return srgbDecode(glm::dvec3(r / 255.0, g / 255.0, b / 255.0));
}

// Row-major literal → glm (column-major) matrix, so expected values read like the reference doc.
inline glm::dmat3 rows(double a00, double a01, double a02, double a10, double a11, double a12, double a20,
                       double a21, double a22) {
    return glm::dmat3(a00, a10, a20, a01, a11, a21, a02, a12, a22);
}

inline ::testing::AssertionResult matrixNear(const glm::dmat3& actual, const glm::dmat3& expected, double tol) {
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            if (!(std::abs(actual[c][r] - expected[c][r]) <= tol)) {
                return ::testing::AssertionFailure()
                       << "element [" << r << "][" << c << "] is " << actual[c][r] << ", expected "
                       << expected[c][r] << " (tolerance " << tol << ")";
            }
        }
    }
    return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult vecNear(const glm::dvec3& actual, const glm::dvec3& expected, double tol) {
    for (int i = 0; i < 3; ++i) {
        if (!(std::abs(actual[i] - expected[i]) <= tol)) {
            return ::testing::AssertionFailure()
                   << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") vs expected ("
                   << expected.x << ", " << expected.y << ", " << expected.z << "): component " << i
                   << " differs by more than " << tol;
        }
    }
    return ::testing::AssertionSuccess();
}

} // namespace eyesim::test
