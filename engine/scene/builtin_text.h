// Text for the built-in scenes: lines of print of a given physical size, rasterised from a
// TrueType font with stb_truetype into one texture atlas, and the textured quads that place each
// line in the world at that size.
//
// Print size is in M units (Sloan & Habel 1956; Sloan 1959): text is "x M" when its lower-case
// x-height subtends 5′ at x metres, so 1 M = 2·tan(2.5′) m = 1.4544 mm of x-height. The x-height
// is the font's own: the top of its 'x' glyph (DejaVu Sans: 1120/2048 em).
//
// Texture convention (the built-in scenes rely on it): UV (0,0) is the bottom-left corner of the
// image, i.e. v = 0 is the LAST row of Texture::rgba (rows are stored top to bottom), v = 1 the
// first — the convention of primitives.h's makePlane, so an image on a plane appears upright.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace eyesim::scene::builtin {

inline constexpr const char* kDejaVuSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// One M unit of x-height in metres: 2·tan(2.5′).
inline constexpr double kMetresPerMUnit = 1.4544410433286e-3;

// A TrueType font file, parsed by stb_truetype.
class Font {
public:
    // Throws InputError naming `path` if it cannot be read or is not a TrueType font.
    explicit Font(const std::filesystem::path& path);
    ~Font();
    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    [[nodiscard]] double xHeightEm() const;  // top of the 'x' glyph above the baseline, in ems
    [[nodiscard]] double capHeightEm() const; // top of the 'H' glyph above the baseline, in ems
    [[nodiscard]] double ascentEm() const;   // typographic ascent above the baseline, in ems
    [[nodiscard]] double descentEm() const;  // typographic descent below the baseline, in ems (> 0)

    struct Impl;
    [[nodiscard]] const Impl& impl() const { return *impl_; }

private:
    std::filesystem::path path_;
    std::unique_ptr<Impl> impl_;
};

// A line of text to set: ASCII (other bytes print as '?'), its physical x-height, and the texel
// density to rasterise it at (texels per metre on the surface it is printed on).
struct TextLine {
    std::string text;
    double xHeightM = 0.0;
    double texelsPerM = 0.0;
};

// One rectangle of a laid-out line, in the line's frame (metres: x along the baseline from the
// line's start, y up from the baseline), and the atlas rectangle it shows.
struct TextChunk {
    glm::dvec2 minM{0.0};
    glm::dvec2 maxM{0.0};
    glm::vec2 uvMin{0.0f};
    glm::vec2 uvMax{0.0f};
};

struct TextLineLayout {
    double advanceM = 0.0;  // pen advance of the whole line (its set width)
    double ascentM = 0.0;   // font ascent at this size
    double descentM = 0.0;  // font descent at this size (> 0)
    double texelsPerM = 0.0;
    std::vector<TextChunk> chunks; // left to right, abutting, cut in the middle of spaces
};

struct TextAtlas {
    Texture texture; // black ink on white paper (sRGB, alpha 255), antialiased in linear light
    std::vector<TextLineLayout> lines;
};

// The set width (pen advance, with kerning) of `text` at x-height `xHeightM`, in metres.
[[nodiscard]] double textAdvanceM(const Font& font, std::string_view text, double xHeightM);

// Lays out and rasterises every line into one atlas no larger than maxSizePx on a side; a line
// wider than that is cut at spaces into chunks that sit side by side in the world. Throws
// std::length_error if the lines do not fit (a programming error in a built-in scene).
[[nodiscard]] TextAtlas buildTextAtlas(const Font& font, std::span<const TextLine> lines, std::string textureName,
                                       int maxSizePx = 2048);

// The quads of one laid-out line. `lineToWorld` maps the line's frame (x along the baseline,
// y up, +z toward the reader; metres) to the world. Normals +z, UVs into the atlas.
[[nodiscard]] Mesh makeTextLineMesh(const TextLineLayout& line, const glm::mat4& lineToWorld);

} // namespace eyesim::scene::builtin
