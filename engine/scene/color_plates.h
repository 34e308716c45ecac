// Pseudo-isochromatic plates (after Ishihara's design) generated from the dichromatic confusion
// lines: a disc of random-size dots on paper, where the dots inside a digit and the dots around it
// differ in colour only ALONG the confusion line of one dichromacy — they excite the two remaining
// cones equally, so that dichromat sees no digit — while normal vision sees a clear hue difference.
// Random per-dot luminance (a scale factor, which keeps a colour on its confusion line) defeats
// brightness cues. builtin:color-plates (builtin_color_plates.cpp) puts them on Unlit planes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace eyesim::scene {

// Whom the plate hides its digit from. Control: a demonstration plate whose digit differs in
// lightness as well as hue, readable by every observer (Ishihara's plate 1).
enum class PlateTarget { Control, Protan, Deutan, Tritan };

struct PlateDot {
    glm::vec2 centrePx;   // texture pixels, x right, y down from the top-left corner
    float radiusPx = 0.0f;
    bool digit = false;   // inside the digit's strokes
    glm::vec3 linearRgb;  // the dot's colour before 8-bit sRGB encoding
};

struct ColorPlate {
    PlateTarget target = PlateTarget::Control;
    std::string digits;
    Texture texture;                 // sizePx × sizePx, 8-bit sRGB, opaque
    std::vector<std::uint8_t> mask;  // per texel, row-major like the texture: 0 paper, 1 background dot, 2 digit dot
    std::vector<PlateDot> dots;
};

inline constexpr std::uint8_t kPlatePaper = 0;
inline constexpr std::uint8_t kPlateBackgroundDot = 1;
inline constexpr std::uint8_t kPlateDigitDot = 2;

// Generates one plate. `digits`: 1–2 characters '0'–'9' drawn as seven-segment strokes;
// sizePx in 128–2048. Deterministic for a given seed. Throws InputError on other digits or sizes.
ColorPlate makeColorPlate(PlateTarget target, std::string_view digits, int sizePx, std::uint32_t seed);

std::string_view toString(PlateTarget target); // "control", "protan", "deutan", "tritan"

} // namespace eyesim::scene
