// Text rasterisation with stb_truetype (libstb-dev) and shelf packing into one atlas.
#include "scene/builtin_text.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "scene/builtin_common.h"
#include "scene/primitives.h"

// The implementation, with every function static to this file (no clash with another user).
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include "stb_truetype.h"

namespace eyesim::scene::builtin {

struct Font::Impl {
    std::vector<unsigned char> data;
    stbtt_fontinfo info{};
    double unitsToEm = 0.0; // 1 / unitsPerEm
    double xHeightUnits = 0.0;
    double capHeightUnits = 0.0;
    double ascentUnits = 0.0;
    double descentUnits = 0.0; // negative, as stored in the font
};

namespace {

constexpr std::uintmax_t kMaxFontBytes = 64u << 20;

std::vector<unsigned char> readFontFile(const std::filesystem::path& path) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        throw InputError("font " + path.string() + ": cannot read (" + ec.message() +
                         "; Debian package fonts-dejavu-core provides DejaVuSans.ttf)");
    }
    if (size == 0 || size > kMaxFontBytes) {
        throw InputError("font " + path.string() + ": size " + std::to_string(size) + " bytes is outside 1–" +
                         std::to_string(kMaxFontBytes));
    }
    std::vector<unsigned char> data(static_cast<std::size_t>(size));
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size))) {
        throw InputError("font " + path.string() + ": cannot read");
    }
    return data;
}

// sRGB encoding of a linear value in [0,1] (IEC 61966-2-1), to 8 bits.
std::uint8_t encodeSrgb(double linear) {
    const double v = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

int glyphFor(const stbtt_fontinfo& info, char c) {
    const auto byte = static_cast<unsigned char>(c);
    const int codepoint = byte >= 32 && byte < 127 ? byte : '?';
    return stbtt_FindGlyphIndex(&info, codepoint);
}

// A line set at one size: glyph indices and pen positions in texels.
struct SetLine {
    float scale = 0.0f;       // font units → texels
    std::vector<int> glyphs;
    std::vector<double> penX; // one per glyph, plus the end
    std::vector<bool> isSpace;
    int top = 0;              // band's first row, relative to the baseline (negative = above)
    int bottom = 0;           // one past the band's last row
};

constexpr int kPadPx = 2; // white margin around each band's ink

SetLine setLine(const Font::Impl& font, const TextLine& line) {
    SetLine set;
    const double emPx = line.xHeightM * line.texelsPerM / (font.xHeightUnits * font.unitsToEm);
    set.scale = static_cast<float>(emPx * font.unitsToEm);
    double pen = 0.0;
    for (std::size_t i = 0; i < line.text.size(); ++i) {
        const int glyph = glyphFor(font.info, line.text[i]);
        int advance = 0;
        int lsb = 0;
        stbtt_GetGlyphHMetrics(&font.info, glyph, &advance, &lsb);
        set.glyphs.push_back(glyph);
        set.penX.push_back(pen);
        set.isSpace.push_back(line.text[i] == ' ');
        pen += advance * static_cast<double>(set.scale);
        if (i + 1 < line.text.size()) {
            pen += stbtt_GetGlyphKernAdvance(&font.info, glyph, glyphFor(font.info, line.text[i + 1])) *
                   static_cast<double>(set.scale);
        }
    }
    set.penX.push_back(pen);
    set.top = -static_cast<int>(std::ceil(font.ascentUnits * set.scale)) - kPadPx;
    set.bottom = static_cast<int>(std::ceil(-font.descentUnits * set.scale)) + kPadPx;
    return set;
}

// A band: texels [x0, x1) of one line (x relative to its pen origin), placed at (atlasX, atlasY).
struct Band {
    std::size_t line = 0;
    int x0 = 0;
    int x1 = 0;
    int atlasX = 0;
    int atlasY = 0;
};

// Cuts a set line into bands no wider than maxWidth, at the middle of spaces.
std::vector<Band> cutLine(const SetLine& set, std::size_t lineIndex, int maxWidth) {
    std::vector<Band> bands;
    const int end = static_cast<int>(std::ceil(set.penX.back())) + kPadPx;
    int start = -kPadPx;
    int lastCut = start;
    for (std::size_t g = 0; g < set.glyphs.size(); ++g) {
        // Does glyph g still fit in the current band? If not, cut at the last space before it
        // (or, inside a word longer than a band, just before g).
        const int glyphEnd = static_cast<int>(std::ceil(set.penX[g + 1])) + kPadPx;
        if (glyphEnd - start > maxWidth) {
            const int cut = lastCut > start ? lastCut : static_cast<int>(std::floor(set.penX[g]));
            if (cut <= start || glyphEnd - cut > maxWidth) {
                throw std::length_error("text: a glyph is wider than the atlas");
            }
            bands.push_back({lineIndex, start, cut, 0, 0});
            start = cut;
        }
        if (set.isSpace[g]) {
            lastCut = static_cast<int>(std::lround(0.5 * (set.penX[g] + set.penX[g + 1])));
        }
    }
    bands.push_back({lineIndex, start, end, 0, 0});
    return bands;
}

} // namespace

Font::Font(const std::filesystem::path& path) : path_(path), impl_(std::make_unique<Impl>()) {
    impl_->data = readFontFile(path);
    const int offset = stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
    if (offset < 0 || stbtt_InitFont(&impl_->info, impl_->data.data(), offset) == 0) {
        throw InputError("font " + path.string() + ": not a TrueType font");
    }
    impl_->unitsToEm = stbtt_ScaleForMappingEmToPixels(&impl_->info, 1.0f);
    int x0 = 0;
    int y0 = 0;
    int x1 = 0;
    int y1 = 0;
    for (const char c : {'x', 'H'}) {
        const int glyph = stbtt_FindGlyphIndex(&impl_->info, c);
        if (glyph == 0 || stbtt_GetGlyphBox(&impl_->info, glyph, &x0, &y0, &x1, &y1) == 0 || y1 <= 0) {
            throw InputError("font " + path.string() + ": has no '" + std::string(1, c) + "' glyph to measure");
        }
        (c == 'x' ? impl_->xHeightUnits : impl_->capHeightUnits) = y1;
    }
    int ascent = 0;
    int descent = 0;
    int lineGap = 0;
    stbtt_GetFontVMetrics(&impl_->info, &ascent, &descent, &lineGap);
    impl_->ascentUnits = ascent;
    impl_->descentUnits = descent;
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

double Font::xHeightEm() const { return impl_->xHeightUnits * impl_->unitsToEm; }
double Font::capHeightEm() const { return impl_->capHeightUnits * impl_->unitsToEm; }
double Font::ascentEm() const { return impl_->ascentUnits * impl_->unitsToEm; }
double Font::descentEm() const { return -impl_->descentUnits * impl_->unitsToEm; }

double textAdvanceM(const Font& font, std::string_view text, double xHeightM) {
    // At one texel per metre the pen positions are in metres.
    return setLine(font.impl(), TextLine{std::string(text), xHeightM, 1.0}).penX.back();
}

TextAtlas buildTextAtlas(const Font& font, std::span<const TextLine> lines, std::string textureName, int maxSizePx) {
    const Font::Impl& f = font.impl();
    // Set every line and cut it into bands.
    std::vector<SetLine> sets;
    std::vector<Band> bands;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (!(lines[i].xHeightM > 0.0) || !(lines[i].texelsPerM > 0.0)) {
            throw std::invalid_argument("text line " + std::to_string(i) + ": x-height and texel density must be positive");
        }
        sets.push_back(setLine(f, lines[i]));
        const std::vector<Band> cut = cutLine(sets.back(), i, maxSizePx - 2);
        bands.insert(bands.end(), cut.begin(), cut.end());
    }

    // Shelf packing, tallest bands first, one white texel between bands and around the atlas.
    std::vector<std::size_t> order(bands.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    auto bandHeight = [&](const Band& b) { return sets[b.line].bottom - sets[b.line].top; };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return bandHeight(bands[a]) > bandHeight(bands[b]); });
    int shelfY = 1;
    int shelfHeight = 0;
    int cursorX = 1;
    int width = 0;
    for (const std::size_t i : order) {
        Band& b = bands[i];
        const int w = b.x1 - b.x0;
        if (cursorX + w + 1 > maxSizePx) {
            shelfY += shelfHeight + 1;
            shelfHeight = 0;
            cursorX = 1;
        }
        b.atlasX = cursorX;
        b.atlasY = shelfY;
        cursorX += w + 1;
        width = std::max(width, cursorX);
        shelfHeight = std::max(shelfHeight, bandHeight(b));
    }
    const int height = shelfY + shelfHeight + 1;
    if (height > maxSizePx) {
        throw std::length_error("text atlas " + textureName + ": " + std::to_string(height) + " texels tall, over " +
                                std::to_string(maxSizePx));
    }

    // Rasterise each glyph once and copy the parts that fall in each of its line's bands.
    std::vector<std::uint8_t> coverage(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    std::vector<unsigned char> glyphBitmap;
    for (std::size_t li = 0; li < sets.size(); ++li) {
        const SetLine& set = sets[li];
        for (std::size_t g = 0; g < set.glyphs.size(); ++g) {
            if (set.isSpace[g]) {
                continue;
            }
            const double originX = std::floor(set.penX[g]);
            const auto shiftX = static_cast<float>(set.penX[g] - originX);
            int bx0 = 0;
            int by0 = 0;
            int bx1 = 0;
            int by1 = 0;
            stbtt_GetGlyphBitmapBoxSubpixel(&f.info, set.glyphs[g], set.scale, set.scale, shiftX, 0.0f, &bx0, &by0, &bx1, &by1);
            const int gw = bx1 - bx0;
            const int gh = by1 - by0;
            if (gw <= 0 || gh <= 0) {
                continue;
            }
            glyphBitmap.assign(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh), 0);
            stbtt_MakeGlyphBitmapSubpixel(&f.info, glyphBitmap.data(), gw, gh, gw, set.scale, set.scale, shiftX, 0.0f,
                                          set.glyphs[g]);
            for (const Band& b : bands) {
                if (b.line != li) {
                    continue;
                }
                for (int j = 0; j < gh; ++j) {
                    const int lineY = by0 + j; // relative to the baseline, down positive
                    if (lineY < set.top || lineY >= set.bottom) {
                        continue;
                    }
                    for (int i = 0; i < gw; ++i) {
                        const int lineX = static_cast<int>(originX) + bx0 + i;
                        if (lineX < b.x0 || lineX >= b.x1) {
                            continue;
                        }
                        const std::size_t at = static_cast<std::size_t>(b.atlasY + lineY - set.top) * static_cast<std::size_t>(width) +
                                               static_cast<std::size_t>(b.atlasX + lineX - b.x0);
                        coverage[at] = std::max(coverage[at], glyphBitmap[static_cast<std::size_t>(j * gw + i)]);
                    }
                }
            }
        }
    }

    // Ink over white paper, blended by coverage in linear light.
    TextAtlas atlas;
    atlas.texture.name = std::move(textureName);
    atlas.texture.width = width;
    atlas.texture.height = height;
    atlas.texture.rgba.resize(coverage.size() * 4);
    std::uint8_t lut[256];
    for (int c = 0; c < 256; ++c) {
        lut[c] = encodeSrgb(1.0 - c / 255.0);
    }
    for (std::size_t i = 0; i < coverage.size(); ++i) {
        const std::uint8_t v = lut[coverage[i]];
        atlas.texture.rgba[4 * i + 0] = v;
        atlas.texture.rgba[4 * i + 1] = v;
        atlas.texture.rgba[4 * i + 2] = v;
        atlas.texture.rgba[4 * i + 3] = 255;
    }

    // Chunks in the line frame, with UVs (v = 0 at the bottom row).
    atlas.lines.resize(lines.size());
    for (std::size_t li = 0; li < lines.size(); ++li) {
        const double metresPerTexel = 1.0 / lines[li].texelsPerM;
        TextLineLayout& layout = atlas.lines[li];
        layout.advanceM = sets[li].penX.back() * metresPerTexel;
        layout.ascentM = f.ascentUnits * sets[li].scale * metresPerTexel;
        layout.descentM = -f.descentUnits * sets[li].scale * metresPerTexel;
        layout.texelsPerM = lines[li].texelsPerM;
    }
    for (const Band& b : bands) { // bands of a line are in left-to-right order
        const SetLine& set = sets[b.line];
        const double metresPerTexel = 1.0 / lines[b.line].texelsPerM;
        TextChunk chunk;
        chunk.minM = {b.x0 * metresPerTexel, -set.bottom * metresPerTexel};
        chunk.maxM = {b.x1 * metresPerTexel, -set.top * metresPerTexel};
        const auto w = static_cast<float>(width);
        const auto h = static_cast<float>(height);
        const int bandRows = set.bottom - set.top;
        chunk.uvMin = {static_cast<float>(b.atlasX) / w, 1.0f - static_cast<float>(b.atlasY + bandRows) / h};
        chunk.uvMax = {static_cast<float>(b.atlasX + b.x1 - b.x0) / w, 1.0f - static_cast<float>(b.atlasY) / h};
        atlas.lines[b.line].chunks.push_back(chunk);
    }
    return atlas;
}

Mesh makeTextLineMesh(const TextLineLayout& line, const glm::mat4& lineToWorld) {
    Mesh mesh;
    for (const TextChunk& c : line.chunks) {
        const glm::dvec2 size = c.maxM - c.minM;
        const glm::dvec2 centre = 0.5 * (c.minM + c.maxM);
        Mesh quad = makePlane(static_cast<float>(size.x), static_cast<float>(size.y),
                              lineToWorld * glm::translate(glm::mat4(1.0f), glm::vec3(glm::vec2(centre), 0.0f)));
        // makePlane's UVs run 0→1 bottom-left to top-right; map them onto the chunk's rectangle.
        for (glm::vec2& uv : quad.uvs) {
            uv = c.uvMin + uv * (c.uvMax - c.uvMin);
        }
        appendMesh(mesh, quad);
    }
    return mesh;
}

} // namespace eyesim::scene::builtin
