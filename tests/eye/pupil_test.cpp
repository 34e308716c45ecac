// Watson & Yellott 2012 unified formula: reference B2 test values (y0 = 28.58).
#include <cmath>

#include <gtest/gtest.h>

#include "eye/pupil.h"

using namespace eyesim::eye;

TEST(Pupil, StanleyDaviesLimits) {
    EXPECT_NEAR(stanleyDaviesPupilMm(846.0, 1.0), 5.8333, 1e-4);
    EXPECT_NEAR(stanleyDaviesPupilMm(1e-12, 1.0), 7.75, 1e-3);
    EXPECT_NEAR(stanleyDaviesPupilMm(1e15, 1.0), 2.0, 1e-2);
}

TEST(Pupil, WatsonYellottReferenceValues) {
    const double field60 = circularFieldAreaDeg2(60.0);
    const double field20 = circularFieldAreaDeg2(20.0);
    EXPECT_NEAR(field60, M_PI * 900.0, 1e-9);
    EXPECT_NEAR(stanleyDaviesPupilMm(100.0 * field60, 1.0), 2.8960, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(100.0, field60, 30.0, 2), 2.8869, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(100.0, field60, 60.0, 2), 2.6958, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(1.0, field60, 30.0, 2), 5.1195, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(100.0, field20, 25.0, 1), 5.1959, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(0.001, field60, 28.58, 2), 7.4851, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(1e4, field60, 28.58, 2), 2.1563, 1e-4);
    EXPECT_NEAR(watsonYellottPupilMm(100.0, 1.0, 28.58, 2), 6.7586, 1e-4);
}
