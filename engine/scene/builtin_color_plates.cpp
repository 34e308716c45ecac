// builtin:color-plates — four pseudo-isochromatic plates at a clinical reading distance of 0.75 m:
// a control plate every observer reads, and plates whose digits vanish for protan, deutan and
// tritan dichromats (see scene/color_plates.h).
//
// Colours (all in linear Rec. 709 RGB): for a plate hiding from dichromacy X, the confusion
// direction d = linearRGB_from_LMS · e_X is the image of the missing cone's LMS axis in the
// Smith–Pokorny model that Brettel 1997 / Viénot 1999 use (eye/colour_lms.h). Background dots take
// base colours p_j − (t/2)·d̂ and digit dots p_j + (t/2)·d̂, so each digit colour lies on the same
// confusion line as a background colour: the remaining two cone excitations are equal, and a
// dichromat's projection (which rebuilds the missing cone from the other two) maps both to one
// colour. t is the largest step (capped at 0.6) that keeps every colour inside [0.02, 0.98].
// Every dot is then scaled by a random factor in [0.55, 1]: a scale keeps a colour on its
// confusion line through black, so it adds brightness noise without giving the digit away.
//
// Layout: the eye at (0, 1.2, 0) looking down −Z; plates of 0.12 m on a 2 × 2 grid of 0.14 m pitch
// in the plane z = −0.75 m, facing the eye, on a mid-grey Unlit board 1 mm behind. Unlit, so each
// texel shows exactly its colour whatever the lighting. 512-px textures: 0.23 mm ≈ 1.1′ a texel.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "eye/colour_lms.h"
#include "glsl/shared/colour.h"
#include "scene/builtin.h"
#include "scene/color_plates.h"
#include "scene/primitives.h"

namespace eyesim::scene {
namespace {

constexpr float kDistanceM = 0.75f;
constexpr float kEyeHeightM = 1.2f;
constexpr float kPlateSizeM = 0.12f;
constexpr float kPlatePitchM = 0.14f;
constexpr int kPlateSizePx = 512;

constexpr glm::vec3 kPaperLinear{0.80f, 0.76f, 0.66f}; // cream paper between the dots
constexpr float kMinLuminanceScale = 0.55f;

// Deterministic uniform numbers from mt19937 (whose output sequence the standard fixes; the
// standard distributions are implementation-defined, so they are not used).
class PlateRandom {
public:
    explicit PlateRandom(std::uint32_t seed) : engine_(seed) {}
    float uniform() { return static_cast<float>(engine_() >> 8) * (1.0f / 16777216.0f); } // [0, 1)
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
    int index(int count) { return std::min(count - 1, static_cast<int>(uniform() * static_cast<float>(count))); }

private:
    std::mt19937 engine_;
};

// Seven-segment digits: segments a (top), b (upper right), c (lower right), d (bottom),
// e (lower left), f (upper left), g (middle) as bits 0–6.
constexpr std::array<std::uint8_t, 10> kSegments{
    0b0111111, 0b0000110, 0b1011011, 0b1001111, 0b1100110,
    0b1101101, 0b1111101, 0b0000111, 0b1111111, 0b1101111,
};

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float h = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::length(p - a - h * ab);
}

// True when p (in units of the glyph height, x right, y up, origin at the cell's bottom-left)
// lies on one of the digit's strokes (capsules of width `stroke`).
bool onDigit(int digit, glm::vec2 p, float cellWidth, float stroke) {
    const float xL = 0.5f * stroke, xR = cellWidth - 0.5f * stroke;
    const float yB = 0.5f * stroke, yM = 0.5f, yT = 1.0f - 0.5f * stroke;
    const std::array<std::array<glm::vec2, 2>, 7> segments{{
        {{{xL, yT}, {xR, yT}}}, {{{xR, yT}, {xR, yM}}}, {{{xR, yM}, {xR, yB}}}, {{{xL, yB}, {xR, yB}}},
        {{{xL, yM}, {xL, yB}}}, {{{xL, yT}, {xL, yM}}}, {{{xL, yM}, {xR, yM}}},
    }};
    for (int s = 0; s < 7; ++s) {
        if ((kSegments[static_cast<std::size_t>(digit)] >> s) & 1u) {
            if (distanceToSegment(p, segments[static_cast<std::size_t>(s)][0], segments[static_cast<std::size_t>(s)][1]) <= 0.5f * stroke) {
                return true;
            }
        }
    }
    return false;
}

// The digit string drawn centred on the plate: glyph height = disc radius.
struct DigitLayout {
    std::string digits;
    float heightPx = 0.0f;
    glm::vec2 bottomLeftPx{0.0f}; // of the first cell, in texture pixels (y down)
    static constexpr float kCellWidth = 0.6f; // in glyph heights
    static constexpr float kCellGap = 0.25f;
    static constexpr float kStroke = 0.2f;

    bool contains(glm::vec2 px) const {
        // To glyph units: x right, y up from the first cell's bottom-left corner.
        const glm::vec2 g((px.x - bottomLeftPx.x) / heightPx, (bottomLeftPx.y - px.y) / heightPx);
        for (std::size_t i = 0; i < digits.size(); ++i) {
            const glm::vec2 local(g.x - static_cast<float>(i) * (kCellWidth + kCellGap), g.y);
            if (local.x >= 0.0f && local.x <= kCellWidth && local.y >= 0.0f && local.y <= 1.0f &&
                onDigit(digits[i] - '0', local, kCellWidth, kStroke)) {
                return true;
            }
        }
        return false;
    }
};

// Colour scheme of one plate: background and digit base colours, and their luminance-scale ranges.
struct PlatePalette {
    std::vector<glm::vec3> background;
    std::vector<glm::vec3> digit;
    float backgroundScaleMin = kMinLuminanceScale, backgroundScaleMax = 1.0f;
    float digitScaleMin = kMinLuminanceScale, digitScaleMax = 1.0f;
};

PlatePalette confusionPalette(int missingCone) {
    const glm::dvec3 d = glm::normalize(eye::lms::confusionDirectionRgb(missingCone));
    // Base colours: an orange-olive family for red-green plates, a grey-lilac one for tritan,
    // jittered in hue along a direction the dichromat does see.
    const bool tritan = missingCone == 2;
    const glm::dvec3 centre = tritan ? glm::dvec3(0.33, 0.36, 0.42) : glm::dvec3(0.42, 0.30, 0.10);
    const glm::dvec3 jitter = glm::normalize(eye::lms::confusionDirectionRgb(tritan ? 0 : 2));
    const std::array<double, 3> offsets{-0.04, 0.0, 0.05};
    std::vector<glm::dvec3> bases;
    for (double o : offsets) bases.push_back(centre + o * jitter);

    // Largest t (≤ 0.6) keeping every base ± t/2·d inside [0.02, 0.98].
    double t = 0.6;
    for (const glm::dvec3& p : bases) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(d[c]) < 1e-9) continue;
            for (double sign : {-1.0, 1.0}) {
                const double limit = (sign * d[c] > 0.0) ? 0.98 - p[c] : p[c] - 0.02;
                t = std::min(t, 2.0 * limit / std::abs(d[c]));
            }
        }
    }
    PlatePalette palette;
    for (const glm::dvec3& p : bases) {
        palette.background.emplace_back(p - 0.5 * t * d);
        palette.digit.emplace_back(p + 0.5 * t * d);
    }
    return palette;
}

PlatePalette controlPalette() {
    // Light grey-blue background against a dark orange-red digit: a lightness step (Rec. 709 Y
    // about 0.35–0.50 against 0.09–0.13) that every observer, achromats included, sees.
    PlatePalette palette;
    palette.background = {{0.45f, 0.50f, 0.60f}, {0.40f, 0.50f, 0.55f}, {0.48f, 0.52f, 0.58f}};
    palette.digit = {{0.55f, 0.12f, 0.05f}, {0.60f, 0.15f, 0.04f}, {0.50f, 0.10f, 0.06f}};
    palette.backgroundScaleMin = 0.7f;
    palette.digitScaleMin = 0.45f;
    palette.digitScaleMax = 0.65f;
    return palette;
}

std::uint8_t toSrgb8(float linear) {
    const float encoded = gpu::es_srgbEncode1(glm::clamp(linear, 0.0f, 1.0f));
    return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

} // namespace

std::string_view toString(PlateTarget target) {
    switch (target) {
    case PlateTarget::Control: return "control";
    case PlateTarget::Protan: return "protan";
    case PlateTarget::Deutan: return "deutan";
    case PlateTarget::Tritan: return "tritan";
    }
    return "?";
}

ColorPlate makeColorPlate(PlateTarget target, std::string_view digits, int sizePx, std::uint32_t seed) {
    if (digits.empty() || digits.size() > 2 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        throw InputError("color plate digits: \"" + std::string(digits) + "\" is not 1–2 digits 0–9");
    }
    if (sizePx < 128 || sizePx > 2048) {
        throw InputError("color plate size: " + std::to_string(sizePx) + " px is outside 128–2048");
    }
    const PlatePalette palette = target == PlateTarget::Control ? controlPalette()
                                 : confusionPalette(target == PlateTarget::Protan   ? 0
                                                    : target == PlateTarget::Deutan ? 1
                                                                                    : 2);
    const float size = static_cast<float>(sizePx);
    const glm::vec2 centre(0.5f * size);
    const float discRadius = 0.47f * size;

    DigitLayout layout;
    layout.digits = std::string(digits);
    layout.heightPx = discRadius;
    const auto count = static_cast<float>(digits.size());
    const float widthPx = layout.heightPx * (count * DigitLayout::kCellWidth + (count - 1.0f) * DigitLayout::kCellGap);
    layout.bottomLeftPx = glm::vec2(centre.x - 0.5f * widthPx, centre.y + 0.5f * layout.heightPx);

    ColorPlate plate;
    plate.target = target;
    plate.digits = std::string(digits);

    // Dart throwing, large dots first: candidate radii shrink from rMax to rMin over the attempts;
    // a candidate is kept when it lies inside the disc and clears every kept dot by `gap`.
    PlateRandom random(seed);
    const float rMin = 0.006f * size, rMax = 0.022f * size, gap = 0.003f * size;
    const float cell = 2.0f * rMax + gap;
    const int gridSize = static_cast<int>(std::ceil(size / cell));
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(gridSize * gridSize));
    const int attempts = 60 * sizePx;
    for (int i = 0; i < attempts; ++i) {
        const float progress = static_cast<float>(i) / static_cast<float>(attempts);
        const float radius = glm::mix(rMax, rMin, std::sqrt(progress)) * random.uniform(0.85f, 1.0f);
        const glm::vec2 p(random.uniform(0.0f, size), random.uniform(0.0f, size));
        if (glm::length(p - centre) > discRadius - radius) continue;
        const int gx = std::min(gridSize - 1, static_cast<int>(p.x / cell));
        const int gy = std::min(gridSize - 1, static_cast<int>(p.y / cell));
        bool clear = true;
        for (int y = std::max(0, gy - 1); clear && y <= std::min(gridSize - 1, gy + 1); ++y) {
            for (int x = std::max(0, gx - 1); clear && x <= std::min(gridSize - 1, gx + 1); ++x) {
                for (int j : grid[static_cast<std::size_t>(y * gridSize + x)]) {
                    const PlateDot& other = plate.dots[static_cast<std::size_t>(j)];
                    if (glm::length(p - other.centrePx) < radius + other.radiusPx + gap) {
                        clear = false;
                        break;
                    }
                }
            }
        }
        if (!clear) continue;
        PlateDot dot;
        dot.centrePx = p;
        dot.radiusPx = radius;
        dot.digit = layout.contains(p);
        const std::vector<glm::vec3>& bases = dot.digit ? palette.digit : palette.background;
        const float scale = dot.digit ? random.uniform(palette.digitScaleMin, palette.digitScaleMax)
                                      : random.uniform(palette.backgroundScaleMin, palette.backgroundScaleMax);
        dot.linearRgb = scale * bases[static_cast<std::size_t>(random.index(static_cast<int>(bases.size())))];
        grid[static_cast<std::size_t>(gy * gridSize + gx)].push_back(static_cast<int>(plate.dots.size()));
        plate.dots.push_back(dot);
    }

    // Raster: paper, then each dot over the texels whose centres it covers (no antialiasing, so a
    // dot is one exact colour and the texture holds only the palette's colours).
    Texture& texture = plate.texture;
    texture.name = "builtin:color-plates/" + std::string(toString(target)) + " " + plate.digits;
    texture.width = sizePx;
    texture.height = sizePx;
    texture.rgba.resize(static_cast<std::size_t>(sizePx) * static_cast<std::size_t>(sizePx) * 4);
    plate.mask.assign(static_cast<std::size_t>(sizePx) * static_cast<std::size_t>(sizePx), kPlatePaper);
    const std::array<std::uint8_t, 3> paper{toSrgb8(kPaperLinear.x), toSrgb8(kPaperLinear.y), toSrgb8(kPaperLinear.z)};
    for (std::size_t i = 0; i < plate.mask.size(); ++i) {
        std::copy(paper.begin(), paper.end(), texture.rgba.begin() + static_cast<std::ptrdiff_t>(4 * i));
        texture.rgba[4 * i + 3] = 255;
    }
    for (const PlateDot& dot : plate.dots) {
        const std::array<std::uint8_t, 3> rgb{toSrgb8(dot.linearRgb.x), toSrgb8(dot.linearRgb.y), toSrgb8(dot.linearRgb.z)};
        const int x0 = std::max(0, static_cast<int>(dot.centrePx.x - dot.radiusPx));
        const int x1 = std::min(sizePx - 1, static_cast<int>(dot.centrePx.x + dot.radiusPx));
        const int y0 = std::max(0, static_cast<int>(dot.centrePx.y - dot.radiusPx));
        const int y1 = std::min(sizePx - 1, static_cast<int>(dot.centrePx.y + dot.radiusPx));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const glm::vec2 texel(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
                if (glm::length(texel - dot.centrePx) > dot.radiusPx) continue;
                const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(sizePx) + static_cast<std::size_t>(x);
                std::copy(rgb.begin(), rgb.end(), texture.rgba.begin() + static_cast<std::ptrdiff_t>(4 * i));
                plate.mask[i] = dot.digit ? kPlateDigitDot : kPlateBackgroundDot;
            }
        }
    }
    return plate;
}

Scene makeColorPlatesScene() {
    struct PlateSpec {
        PlateTarget target;
        const char* digits;
        glm::vec2 offsetM; // from the line of sight: x right, y up
    };
    const std::array<PlateSpec, 4> specs{{
        {PlateTarget::Control, "12", {-0.5f * kPlatePitchM, 0.5f * kPlatePitchM}},
        {PlateTarget::Protan, "74", {0.5f * kPlatePitchM, 0.5f * kPlatePitchM}},
        {PlateTarget::Deutan, "29", {-0.5f * kPlatePitchM, -0.5f * kPlatePitchM}},
        {PlateTarget::Tritan, "56", {0.5f * kPlatePitchM, -0.5f * kPlatePitchM}},
    }};

    Scene scene;
    scene.name = "builtin:color-plates";
    scene.eye.position = {0.0f, kEyeHeightM, 0.0f};
    scene.eye.lookAt = {0.0f, kEyeHeightM, -kDistanceM};
    scene.eye.up = {0.0f, 1.0f, 0.0f};
    scene.fixationDistanceM = kDistanceM;
    scene.background.top = scene.background.bottom = glm::vec3(0.18f);
    scene.ambient = glm::vec3(0.0f);

    // A mid-grey board behind the plates.
    Material board;
    board.name = "plate board";
    board.kind = MaterialKind::Unlit;
    board.emission = glm::vec3(0.2f);
    scene.materials.push_back(board);
    Mesh boardMesh = makePlane(2.0f * kPlatePitchM + 0.06f, 2.0f * kPlatePitchM + 0.06f,
                               glm::translate(glm::mat4(1.0f), {0.0f, kEyeHeightM, -kDistanceM - 0.001f}));
    boardMesh.name = "plate board";
    boardMesh.material = 0;
    scene.meshes.push_back(std::move(boardMesh));

    std::uint32_t seed = 1;
    for (const PlateSpec& spec : specs) {
        ColorPlate plate = makeColorPlate(spec.target, spec.digits, kPlateSizePx, seed++);
        Material material;
        material.name = "plate " + std::string(toString(spec.target));
        material.kind = MaterialKind::Unlit;
        material.emission = glm::vec3(1.0f); // shows the texture's colour exactly
        material.texture = static_cast<int>(scene.textures.size());
        scene.textures.push_back(std::move(plate.texture));
        scene.materials.push_back(material);

        Mesh mesh = makePlane(kPlateSizeM, kPlateSizeM,
                              glm::translate(glm::mat4(1.0f), {spec.offsetM.x, kEyeHeightM + spec.offsetM.y, -kDistanceM}));
        mesh.name = "plate " + std::string(toString(spec.target)) + " (" + spec.digits + ")";
        mesh.material = static_cast<int>(scene.materials.size() - 1);
        scene.meshes.push_back(std::move(mesh));
    }
    return scene;
}

} // namespace eyesim::scene
