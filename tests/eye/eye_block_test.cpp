// packEyeBlock: the GPU contract of glsl/shared/eye_layout.h (eye space, column-major, units).
#include <gtest/gtest.h>

#include "core/error.h"
#include "eye/chromatic.h"
#include "eye/eye_block.h"

using namespace eyesim::eye;

TEST(EyeBlock, PacksFocusLensPupilRetinaSampling) {
    EyeModel m;
    m.refraction = {-2.0, -1.0, 30.0};
    m.correction.glasses = Prescription{-1.0, -0.5, 60.0};
    m.pupil.diameterMm = 5.0;
    m.stilesCrawfordRho = 0.05;
    const EyeState s = resolveEyeState(m, 6.0);
    const RetinaGrid grid = retinaFromFov(320, 240, 30.0);
    const eyesim::gpu::EyeBlock b = packEyeBlock(s, grid, {PupilSampler::Stratified, 32, 0, 0}, 7, 11);
    // Column-major (F00, F10, F01, F11), eye space.
    EXPECT_FLOAT_EQ(b.focus.x, static_cast<float>(s.focusEye[0][0]));
    EXPECT_FLOAT_EQ(b.focus.y, static_cast<float>(s.focusEye[0][1]));
    EXPECT_FLOAT_EQ(b.focus.w, static_cast<float>(s.focusEye[1][1]));
    // Eye-space off-diagonal of −R: R_eye01 = −R_tabo01 and R_tabo01 = −C sinα cosα for the corneal Rx.
    const Prescription c = vertexTransfer(m.refraction, 0.012);
    const double rTabo01 = -c.cylinderD * std::sin(M_PI / 6) * std::cos(M_PI / 6);
    EXPECT_NEAR(b.focus.z, static_cast<float>(rTabo01), 1e-6); // F01 = −R_eye01 = +R_tabo01
    const Mat2 lens = powerMatrixEye(*m.correction.glasses);
    EXPECT_FLOAT_EQ(b.lens.z, static_cast<float>(lens[1][0]));
    EXPECT_FLOAT_EQ(b.pupil.x, 2.5e-3f);
    EXPECT_FLOAT_EQ(b.pupil.y, 0.012f);
    EXPECT_FLOAT_EQ(b.pupil.z, 0.05f);
    EXPECT_FLOAT_EQ(b.pupil.w, 0.0f);
    EXPECT_GT(b.retina.x, 0.0f);
    EXPECT_LT(b.retina.y, 0.0f);
    EXPECT_EQ(b.sampling, glm::uvec4(ES_SAMPLER_STRATIFIED, 32, 0, 0));
    EXPECT_EQ(b.frame, glm::uvec4(7, 11, 0, 1));
    // LCA off: one neutral band.
    EXPECT_EQ(b.lcaBands[0], glm::vec4(0.0f, 1.0f, 1.0f, 1.0f));
}

TEST(EyeBlock, NoGlassesMeansNoLens) {
    const EyeState s = resolveEyeState(EyeModel{}, 6.0);
    const eyesim::gpu::EyeBlock b = packEyeBlock(s, retinaFromFov(64, 64, 40.0), {}, 0, 0);
    EXPECT_EQ(b.lens, glm::vec4(0.0f));
    EXPECT_EQ(b.pupil.y, 0.0f);
}

TEST(EyeBlock, HigherOrderZernikeOnly) {
    EyeModel m;
    m.zernike = ZernikeWavefront{3.0, {0.5, 0.2, 0.1, 0.3, 0.4, 0.5, 0.0, 0.12, 0.0, 0.0, 0.0, 0.0, 0.08}};
    const EyeState s = resolveEyeState(m, 6.0);
    const eyesim::gpu::EyeBlock b = packEyeBlock(s, retinaFromFov(64, 64, 40.0), {}, 0, 0);
    EXPECT_EQ(b.frame.z, 13u);
    EXPECT_FLOAT_EQ(b.pupil.w, 3e-3f);
    EXPECT_EQ(b.zernike[0], glm::vec4(0.0f)); // piston/tilt dropped, j = 3 folded into R
    EXPECT_FLOAT_EQ(b.zernike[1].x, 0.0f);    // j = 4, 5 folded into R
    EXPECT_FLOAT_EQ(b.zernike[1].w, 0.12f);   // j = 7
    EXPECT_FLOAT_EQ(b.zernike[3].x, 0.08f);   // j = 12
}

TEST(EyeBlock, ChromaticBands) {
    // Thibos 1992 reference table (relative to 589 nm and 555 nm).
    EXPECT_NEAR(chromaticDifferenceD(589.0, 400.0), -1.7179, 1e-4);
    EXPECT_NEAR(chromaticDifferenceD(589.0, 700.0), 0.3860, 1e-4);
    EXPECT_NEAR(chromaticDifferenceD(555.0, 450.0), -0.8271, 1e-4);
    EXPECT_NEAR(chromaticDifferenceD(555.0, 650.0), 0.4050, 1e-4);
    EXPECT_NEAR(chromaticDifferenceD(400.0, 700.0), 2.104, 1e-3);
    EyeModel m;
    m.chromaticAberration = true;
    const EyeState s = resolveEyeState(m, 6.0);
    const eyesim::gpu::EyeBlock b = packEyeBlock(s, retinaFromFov(64, 64, 40.0), {}, 0, 0);
    ASSERT_EQ(b.frame.w, 3u);
    glm::vec3 sum(0.0f);
    for (unsigned i = 0; i < b.frame.w; ++i) sum += glm::vec3(b.lcaBands[i].y, b.lcaBands[i].z, b.lcaBands[i].w);
    EXPECT_EQ(sum, glm::vec3(1.0f));
    EXPECT_GT(b.lcaBands[0].x, 0.0f); // red: hyperopic relative to 555 nm
    EXPECT_LT(b.lcaBands[2].x, 0.0f); // blue: myopic
    EXPECT_NEAR(b.lcaBands[2].x, chromaticDifferenceD(555.0, 464.0), 1e-6);
}

TEST(EyeBlock, SamplingValidation) {
    EXPECT_THROW(validateSampling({PupilSampler::Stratified, 0, 0, 0}), eyesim::InputError);
    EXPECT_THROW(validateSampling({PupilSampler::Paper, 0, 3, 2}), eyesim::InputError); // odd n
    EXPECT_THROW(validateSampling({PupilSampler::Paper, 0, 64, 64}), eyesim::InputError); // 4097 rays
    EXPECT_NO_THROW(validateSampling({PupilSampler::Paper, 0, 8, 6}));
}
