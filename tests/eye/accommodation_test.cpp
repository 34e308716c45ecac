// Hofstetter 1950 amplitudes (reference B1 table) and A = clamp(1/z + M, 0, AA).
#include <gtest/gtest.h>

#include "eye/accommodation.h"
#include "eye/eye.h"

using namespace eyesim::eye;

TEST(Accommodation, HofstetterTable) {
    struct Row { double age, min, avg, max; };
    const Row rows[] = {{10, 12.50, 15.50, 21.00}, {20, 10.00, 12.50, 17.00}, {30, 7.50, 9.50, 13.00},
                        {40, 5.00, 6.50, 9.00},    {45, 3.75, 5.00, 7.00},    {50, 2.50, 3.50, 5.00},
                        {60, 0.00, 0.50, 1.00}};
    for (const Row& r : rows) {
        EXPECT_NEAR(hofstetterAmplitudeD(r.age, HofstetterCurve::Minimum), r.min, 1e-12) << r.age;
        EXPECT_NEAR(hofstetterAmplitudeD(r.age, HofstetterCurve::Average), r.avg, 1e-12) << r.age;
        EXPECT_NEAR(hofstetterAmplitudeD(r.age, HofstetterCurve::Maximum), r.max, 1e-12) << r.age;
    }
    EXPECT_EQ(hofstetterAmplitudeD(80.0), 0.0); // 18.5 − 24 < 0 → clamped
}

TEST(Accommodation, AmplitudeSources) {
    EyeModel m;
    m.ageYears = 40.0;
    EXPECT_DOUBLE_EQ(amplitudeOf(m), 6.5); // default: Hofstetter average
    m.accommodationAmplitudeD = 2.25;
    EXPECT_DOUBLE_EQ(amplitudeOf(m), 2.25);
    m.iol = true;
    EXPECT_DOUBLE_EQ(amplitudeOf(m), 0.0); // pseudophakic
}

TEST(Accommodation, ClampedToTheAmplitude) {
    // A = clamp(1/z + M, 0, AA) with L_e = −1/z.
    EXPECT_DOUBLE_EQ(accommodationForVergenceD(-1.0 / 0.4, 0.0, 6.5), 2.5);  // emmetrope reading
    EXPECT_DOUBLE_EQ(accommodationForVergenceD(-1.0 / 0.4, -3.0, 6.5), 0.0); // −3 myope at 40 cm: none needed
    EXPECT_DOUBLE_EQ(accommodationForVergenceD(-1.0 / 0.25, 0.0, 2.0), 2.0); // presbyope: capped at AA
    EXPECT_DOUBLE_EQ(accommodationForVergenceD(-1.0 / 6.0, 2.0, 6.5), 2.0 + 1.0 / 6.0); // hyperope
}
