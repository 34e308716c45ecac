// glsl/shared/colour.h compiled as C++: the block layout, and the shared functions (what the GPU
// colour pass runs) against the double-precision CPU reference and the published vectors.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>

#include "colour_test_util.h"
#include "core/error.h"
#include "eye/colour_block.h"
#include "glsl/shared/colour.h"

namespace eyesim::eye {
namespace {

using test::vecNear;

TEST(ColourBlock, Std430LayoutIsAllVec4) {
    EXPECT_EQ(sizeof(gpu::ColourBlock), 144u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, m1Row0), 0u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, m1Row2), 32u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, m2Row0), 48u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, m2Row2), 80u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, sepNormal), 96u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, mode), 112u);
    EXPECT_EQ(offsetof(gpu::ColourBlock, params), 128u);
}

TEST(ColourBlock, PacksModesAndParameters) {
    const gpu::ColourBlock id = packColourBlock(makeCvdTransform(CvdType::None), 1.0, false);
    EXPECT_EQ(id.mode, glm::uvec4(ES_CVD_IDENTITY, ES_TONEMAP_NONE, ES_OUTPUT_SRGB, 0u));
    const gpu::ColourBlock m = packColourBlock(makeCvdTransform(CvdType::Protan, 0.7), 2.5, true, true);
    EXPECT_EQ(m.mode, glm::uvec4(ES_CVD_MATRIX, ES_TONEMAP_ACES, ES_OUTPUT_LINEAR, 0u));
    EXPECT_FLOAT_EQ(m.params.x, 2.5f);
    EXPECT_FLOAT_EQ(m.params.y, 0.7f);
    // Row 0 of the Machado protan matrix at 0.7, as published (reference A1).
    EXPECT_FLOAT_EQ(m.m1Row0.x, 0.319627f);
    EXPECT_FLOAT_EQ(m.m1Row0.y, 0.849633f);
    EXPECT_FLOAT_EQ(m.m1Row0.z, -0.169261f);
    const gpu::ColourBlock b = packColourBlock(makeCvdTransform(CvdType::Tritan, 1.0), 1.0, false);
    EXPECT_EQ(b.mode.x, ES_CVD_HALF_PLANES);
    EXPECT_NEAR(b.sepNormal.x, 0.03901461, 1e-8);
    EXPECT_NEAR(b.m2Row2.x, -0.37562388, 1e-7);
}

TEST(ColourBlock, ExposureMustBeFinitePositive) {
    const CvdTransform t = makeCvdTransform(CvdType::None);
    try {
        packColourBlock(t, -1.5, false);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "exposure: -1.5 is not a finite number > 0");
    }
    EXPECT_THROW(packColourBlock(t, 0.0, false), InputError);
    EXPECT_THROW(packColourBlock(t, -1.0, false), InputError);
    EXPECT_THROW(packColourBlock(t, std::nan(""), false), InputError);
}

TEST(SharedColour, ApplyCvdEqualsTheCpuReference) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> u(-0.1, 1.5);
    for (CvdModel model : {CvdModel::Auto, CvdModel::Machado, CvdModel::Brettel, CvdModel::Vienot}) {
        for (CvdType type : {CvdType::None, CvdType::Protan, CvdType::Deutan, CvdType::Tritan, CvdType::Achromat}) {
            for (double s : {0.0, 0.33, 0.55, 1.0}) {
                const CvdTransform t = makeCvdTransform(type, s, model);
                const gpu::ColourBlock block = packColourBlock(t, 1.0, false, true);
                for (int i = 0; i < 200; ++i) {
                    const glm::dvec3 c(u(rng), u(rng), u(rng));
                    const glm::dvec3 gpuOut(gpu::es_applyCvd(block, glm::vec3(c)));
                    // float arithmetic on entries ≤ 1.3 and inputs ≤ 1.5: a few float ulps.
                    EXPECT_TRUE(vecNear(gpuOut, applyCvd(t, c), 2e-6))
                        << toString(model) << " " << toString(type) << " s=" << s;
                }
            }
        }
    }
}

TEST(SharedColour, SrgbCurveIsTheIecPiecewiseFunction) {
    for (int i = 0; i <= 255; ++i) {
        const double encoded = i / 255.0;
        const double linear = test::srgbDecode(encoded);
        EXPECT_NEAR(gpu::es_srgbDecode1(static_cast<float>(encoded)), linear, 1e-6) << i;
        EXPECT_NEAR(gpu::es_srgbEncode1(static_cast<float>(linear)), encoded, 1e-6) << i;
    }
    // Both segments and the break points (IEC 61966-2-1): 0.04045 ↔ 0.0031308, 12.92 slope below.
    EXPECT_NEAR(gpu::es_srgbDecode1(0.02f), 0.02 / 12.92, 1e-9);
    EXPECT_NEAR(gpu::es_srgbDecode1(0.5f), 0.2140411, 1e-6);
    EXPECT_NEAR(gpu::es_srgbEncode1(0.0031308f), 0.04044994, 1e-6);
    EXPECT_NEAR(gpu::es_srgbEncode1(0.18f), 0.4613561, 1e-6);
    EXPECT_EQ(gpu::es_srgbEncode1(0.0f), 0.0f);
    EXPECT_NEAR(gpu::es_srgbEncode1(1.0f), 1.0, 1e-6);
    const glm::vec3 v = gpu::es_srgbEncode(gpu::es_srgbDecode(glm::vec3(0.1f, 0.5f, 0.9f)));
    EXPECT_TRUE(vecNear(glm::dvec3(v), {0.1, 0.5, 0.9}, 1e-6));
}

TEST(SharedColour, ColourPassReproducesEncodedReferenceVectors) {
    // Reference A2 vectors, through the whole pass (decode → CVD → exposure 1 → clamp → encode).
    struct V { CvdType type; CvdModel model; int in[3]; glm::dvec3 out; };
    const V vectors[] = {
        {CvdType::Protan, CvdModel::Brettel, {0, 0, 255}, {0.000000, 0.217795, 1.000000}},
        {CvdType::Deutan, CvdModel::Brettel, {200, 100, 50}, {0.600955, 0.521206, 0.167049}},
        {CvdType::Tritan, CvdModel::Auto, {0, 255, 0}, {0.472877, 0.913930, 1.000000}},
        {CvdType::Protan, CvdModel::Vienot, {50, 100, 200}, {0.376055, 0.376055, 0.784082}},
        {CvdType::Deutan, CvdModel::Auto, {50, 100, 200}, {0.000000, 0.384136, 0.776465}},
        {CvdType::Tritan, CvdModel::Machado, {200, 100, 50}, {0.859527, 0.309516, 0.350087}},
    };
    for (const V& v : vectors) {
        const gpu::ColourBlock block = packColourBlock(makeCvdTransform(v.type, 1.0, v.model), 1.0, false);
        const glm::vec3 in = gpu::es_srgbDecode(glm::vec3(v.in[0], v.in[1], v.in[2]) / 255.0f);
        EXPECT_TRUE(vecNear(glm::dvec3(gpu::es_colourPass(block, in)), v.out, 3e-6))
            << toString(v.model) << " " << toString(v.type);
    }
}

TEST(SharedColour, DefaultPassRoundTripsAnImageAndExposureScalesLinearly) {
    const gpu::ColourBlock block = packColourBlock(makeCvdTransform(CvdType::None), 1.0, false);
    for (int i = 0; i <= 255; i += 5) {
        const float e = static_cast<float>(i) / 255.0f;
        const glm::vec3 out = gpu::es_colourPass(block, gpu::es_srgbDecode(glm::vec3(e)));
        EXPECT_NEAR(out.x * 255.0, i, 1e-3);
    }
    const gpu::ColourBlock twice = packColourBlock(makeCvdTransform(CvdType::None), 2.0, false, true);
    EXPECT_TRUE(vecNear(glm::dvec3(gpu::es_colourPass(twice, glm::vec3(0.25f, 3.0f, -0.5f))), {0.5, 6.0, -1.0}, 0.0));
    // sRGB output clamps: above-white radiance saturates, negative goes to 0.
    EXPECT_TRUE(vecNear(glm::dvec3(gpu::es_colourPass(block, glm::vec3(2.0f, -1.0f, 0.0f))), {1.0, 0.0, 0.0}, 1e-6));
}

TEST(SharedColour, AcesFitIsNarkowicz2015) {
    // f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14): f(0) = 0, f(1) = 2.54/3.16, monotone, saturates.
    EXPECT_EQ(gpu::es_toneMapAces(glm::vec3(0.0f)).x, 0.0f);
    EXPECT_NEAR(gpu::es_toneMapAces(glm::vec3(1.0f)).x, 2.54 / 3.16, 1e-6);
    EXPECT_NEAR(gpu::es_toneMapAces(glm::vec3(0.18f)).x, 0.18 * (2.51 * 0.18 + 0.03) / (0.18 * (2.43 * 0.18 + 0.59) + 0.14), 1e-6);
    EXPECT_EQ(gpu::es_toneMapAces(glm::vec3(100.0f)).x, 1.0f);
    EXPECT_EQ(gpu::es_toneMapAces(glm::vec3(-1.0f)).x, 0.0f);
    float previous = 0.0f;
    for (int i = 1; i <= 100; ++i) {
        const float y = gpu::es_toneMapAces(glm::vec3(static_cast<float>(i) * 0.1f)).x;
        EXPECT_GE(y, previous);
        previous = y;
    }
}

} // namespace
} // namespace eyesim::eye
