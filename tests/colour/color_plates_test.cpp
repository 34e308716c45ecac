// builtin:color-plates: each plate's digit vanishes for the dichromat it targets (simulated with
// this project's Brettel 1997 and Viénot 1999 transforms) and stands out for normal vision and
// for the other kinds of colour vision; brightness alone does not give it away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include "colour_test_util.h"
#include "core/error.h"
#include "eye/colour_vision.h"
#include "scene/builtin.h"
#include "scene/color_plates.h"

namespace eyesim {
namespace {

using eye::CvdModel;
using eye::CvdType;
using scene::PlateTarget;

// CIELAB (D65) of linear sRGB, CIE 1976 (IEC 61966-2-1 RGB→XYZ matrix).
glm::dvec3 lab(const glm::dvec3& rgb) {
    const glm::dvec3 xyz(0.4124 * rgb.x + 0.3576 * rgb.y + 0.1805 * rgb.z,
                         0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z,
                         0.0193 * rgb.x + 0.1192 * rgb.y + 0.9505 * rgb.z);
    const glm::dvec3 white(0.95047, 1.0, 1.08883);
    const auto f = [](double t) {
        constexpr double e = 6.0 / 29.0;
        return t > e * e * e ? std::cbrt(t) : t / (3.0 * e * e) + 4.0 / 29.0;
    };
    const glm::dvec3 n(f(xyz.x / white.x), f(xyz.y / white.y), f(xyz.z / white.z));
    return {116.0 * n.y - 16.0, 500.0 * (n.x - n.y), 200.0 * (n.y - n.z)};
}

// The distinct texel colours of a plate's background dots and digit dots, decoded to linear RGB.
struct PlateColours {
    std::vector<glm::dvec3> background;
    std::vector<glm::dvec3> digit;
};

PlateColours plateColours(const scene::ColorPlate& plate) {
    std::map<std::tuple<int, int, int, int>, glm::dvec3> unique;
    for (std::size_t i = 0; i < plate.mask.size(); ++i) {
        if (plate.mask[i] == scene::kPlatePaper) continue;
        const int r = plate.texture.rgba[4 * i], g = plate.texture.rgba[4 * i + 1], b = plate.texture.rgba[4 * i + 2];
        unique[{plate.mask[i], r, g, b}] = test::srgb8Decode(r, g, b);
    }
    PlateColours colours;
    for (const auto& [key, linear] : unique) {
        (std::get<0>(key) == scene::kPlateDigitDot ? colours.digit : colours.background).push_back(linear);
    }
    return colours;
}

// For each digit colour, the ΔE*ab (as seen through `t`) to the nearest background colour; returns
// the largest (worst case: does any digit dot stand out?) and the smallest (does every one?).
struct Separation {
    double maxNearest = 0.0;
    double minNearest = std::numeric_limits<double>::infinity();
};

Separation separation(const PlateColours& c, const eye::CvdTransform& t) {
    std::vector<glm::dvec3> background;
    for (const glm::dvec3& rgb : c.background) background.push_back(lab(eye::applyCvd(t, rgb)));
    Separation s;
    for (const glm::dvec3& rgb : c.digit) {
        const glm::dvec3 d = lab(eye::applyCvd(t, rgb));
        double nearest = std::numeric_limits<double>::infinity();
        for (const glm::dvec3& b : background) nearest = std::min(nearest, glm::length(d - b));
        s.maxNearest = std::max(s.maxNearest, nearest);
        s.minNearest = std::min(s.minNearest, nearest);
    }
    return s;
}

CvdType hiddenFrom(PlateTarget target) {
    return target == PlateTarget::Protan ? CvdType::Protan : target == PlateTarget::Deutan ? CvdType::Deutan : CvdType::Tritan;
}

const eye::CvdTransform kNormal = eye::makeCvdTransform(CvdType::None);

class ConfusionPlate : public ::testing::TestWithParam<PlateTarget> {};

TEST_P(ConfusionPlate, DigitVanishesForItsDichromatAndStandsOutForNormalVision) {
    const scene::ColorPlate plate = scene::makeColorPlate(GetParam(), "74", 512, 7);
    const PlateColours colours = plateColours(plate);
    ASSERT_GT(colours.digit.size(), 30u);
    ASSERT_GT(colours.background.size(), 100u);

    // Normal vision: no digit dot has a background dot of near its colour (ΔE*ab ≥ 20 for all).
    EXPECT_GT(separation(colours, kNormal).minNearest, 20.0);

    // The targeted dichromat, full severity: every digit dot matches some background dot to within
    // ΔE*ab 1.5. Brettel and Viénot project exactly along the confusion line, so 8-bit quantisation
    // is the only residue (measured ≤ 0.45); `auto` is Machado for protan/deutan, whose published
    // matrices are not exact projections (measured ≤ 1.2), and Brettel for tritan. Machado's tritan
    // matrix is not asserted: it is not a tritanope model (reference A1) and leaves ΔE ≈ 11.
    const CvdType type = hiddenFrom(GetParam());
    for (CvdModel model : {CvdModel::Auto, CvdModel::Brettel, CvdModel::Vienot}) {
        EXPECT_LT(separation(colours, eye::makeCvdTransform(type, 1.0, model)).maxNearest, 1.5)
            << toString(model);
    }
    // Half severity (an anomalous trichromat in the Brettel blend) still sees the digit.
    EXPECT_GT(separation(colours, eye::makeCvdTransform(type, 0.5, CvdModel::Brettel)).minNearest, 8.0);
}

TEST_P(ConfusionPlate, TheOtherAxisOfColourVisionStillSeesTheDigit) {
    // Red–green plates stay readable for a tritan, the tritan plate for protans and deutans. (A
    // protan plate's L-only step looks to a deutan mostly like a lightness step, which the
    // luminance noise hides; as with Ishihara's screening plates, the red–green plates are not
    // meant to tell protans from deutans, so that pair is not asserted.)
    const scene::ColorPlate plate = scene::makeColorPlate(GetParam(), "74", 512, 7);
    const PlateColours colours = plateColours(plate);
    const std::vector<CvdType> others = GetParam() == PlateTarget::Tritan
                                            ? std::vector<CvdType>{CvdType::Protan, CvdType::Deutan}
                                            : std::vector<CvdType>{CvdType::Tritan};
    for (CvdType other : others) {
        EXPECT_GT(separation(colours, eye::makeCvdTransform(other, 1.0, CvdModel::Brettel)).minNearest, 5.0)
            << toString(other);
    }
}

TEST_P(ConfusionPlate, BrightnessDoesNotRevealTheDigit) {
    // For normal vision, the Rec. 709 luminance ranges of digit and background dots overlap over
    // at least half of the narrower range, so the digit is found by hue, not by brightness.
    const PlateColours colours = plateColours(scene::makeColorPlate(GetParam(), "74", 512, 7));
    const auto range = [](const std::vector<glm::dvec3>& set) {
        double lo = 1e9, hi = -1e9;
        for (const glm::dvec3& c : set) {
            const double y = 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
        return std::pair(lo, hi);
    };
    const auto [dLo, dHi] = range(colours.digit);
    const auto [bLo, bHi] = range(colours.background);
    const double overlap = std::min(dHi, bHi) - std::max(dLo, bLo);
    EXPECT_GT(overlap, 0.5 * std::min(dHi - dLo, bHi - bLo));
}

INSTANTIATE_TEST_SUITE_P(Plates, ConfusionPlate,
                         ::testing::Values(PlateTarget::Protan, PlateTarget::Deutan, PlateTarget::Tritan),
                         [](const auto& paramInfo) { return std::string(scene::toString(paramInfo.param)); });

TEST(ControlPlate, EveryObserverSeesTheDigit) {
    const PlateColours colours = plateColours(scene::makeColorPlate(PlateTarget::Control, "12", 512, 3));
    EXPECT_GT(separation(colours, kNormal).minNearest, 20.0);
    for (CvdType type : {CvdType::Protan, CvdType::Deutan, CvdType::Tritan, CvdType::Achromat}) {
        EXPECT_GT(separation(colours, eye::makeCvdTransform(type, 1.0)).minNearest, 15.0) << toString(type);
    }
}

TEST(ColorPlate, DigitMaskFollowsTheSevenSegmentGlyph) {
    // "1" lights segments b and c only: the digit dots sit right of the plate centre, in a column
    // spanning most of the glyph height; the plate is deterministic for a seed.
    const scene::ColorPlate one = scene::makeColorPlate(PlateTarget::Protan, "1", 256, 5);
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    int digitDots = 0;
    for (const scene::PlateDot& dot : one.dots) {
        if (!dot.digit) continue;
        ++digitDots;
        minX = std::min(minX, double(dot.centrePx.x));
        maxX = std::max(maxX, double(dot.centrePx.x));
        minY = std::min(minY, double(dot.centrePx.y));
        maxY = std::max(maxY, double(dot.centrePx.y));
    }
    ASSERT_GT(digitDots, 5);
    EXPECT_GT(minX, 128.0);                 // right half (segment b/c are on the right of the cell)
    EXPECT_LT(maxX - minX, 0.2 * 0.47 * 256 + 2 * 0.022 * 256); // one stroke wide (+ a dot)
    EXPECT_GT(maxY - minY, 0.7 * 0.47 * 256); // most of the glyph height
    const scene::ColorPlate again = scene::makeColorPlate(PlateTarget::Protan, "1", 256, 5);
    EXPECT_EQ(one.texture.rgba, again.texture.rgba);
    EXPECT_THROW(scene::makeColorPlate(PlateTarget::Protan, "7a", 256, 5), InputError);
    EXPECT_THROW(scene::makeColorPlate(PlateTarget::Protan, "123", 256, 5), InputError);
    EXPECT_THROW(scene::makeColorPlate(PlateTarget::Protan, "7", 64, 5), InputError);
}

TEST(ColorPlatesScene, FourUnlitPlatesAtReadingDistance) {
    const scene::Scene s = scene::makeColorPlatesScene();
    EXPECT_DOUBLE_EQ(s.fixationDistanceM, 0.75);
    ASSERT_EQ(s.textures.size(), 4u);
    int plates = 0;
    for (const scene::Mesh& mesh : s.meshes) {
        const scene::Material& m = s.materials.at(static_cast<std::size_t>(mesh.material));
        EXPECT_EQ(m.kind, scene::MaterialKind::Unlit) << mesh.name;
        if (m.texture < 0) continue;
        ++plates;
        EXPECT_EQ(m.emission, glm::vec3(1.0f)) << mesh.name; // texture colours shown exactly
        EXPECT_EQ(s.textures.at(static_cast<std::size_t>(m.texture)).width, 512);
        // Every vertex lies in the plane 0.75 m in front of the eye.
        for (const glm::vec3& p : mesh.positions) {
            EXPECT_NEAR(s.eye.position.z - p.z, 0.75, 1e-6) << mesh.name;
        }
    }
    EXPECT_EQ(plates, 4);
}

} // namespace
} // namespace eyesim
