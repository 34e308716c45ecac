// The text rasteriser behind the near card, the street's print and the dial's numerals: font
// errors, size scaling, cutting long lines into abutting chunks, and the printed size measured
// back from the texture.
#include "scene/builtin_text.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "scene_checks.h"

namespace eyesim::scene::builtin {
namespace {

std::string errorOf(const std::filesystem::path& path) {
    try {
        Font font(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Text, MissingOrInvalidFontIsAnInputErrorNamingThePath) {
    const std::string missing = errorOf("/nonexistent/NoSuchFont.ttf");
    EXPECT_NE(missing.find("/nonexistent/NoSuchFont.ttf"), std::string::npos) << missing;

    const std::filesystem::path junk = std::filesystem::temp_directory_path() / "eyesim_builtin_not_a_font.ttf";
    {
        std::ofstream out(junk, std::ios::binary);
        out << "this is not a TrueType font, just text padding it out to a few dozen bytes";
    }
    const std::string invalid = errorOf(junk);
    std::filesystem::remove(junk);
    EXPECT_NE(invalid.find(junk.string()), std::string::npos) << invalid;
    EXPECT_NE(invalid.find("TrueType"), std::string::npos) << invalid;
}

TEST(Text, DejaVuSansMetricsAreThePublishedOnes) {
    const Font font(kDejaVuSansPath);
    // DejaVu Sans: 2048 units per em, 'x' top at 1120, 'H' top at 1493.
    EXPECT_NEAR(font.xHeightEm(), 1120.0 / 2048.0, 1e-9);
    EXPECT_NEAR(font.capHeightEm(), 1493.0 / 2048.0, 1e-9);
    EXPECT_GT(font.ascentEm(), font.capHeightEm());
    EXPECT_GT(font.descentEm(), 0.0);
}

TEST(Text, SetWidthScalesWithSize) {
    const Font font(kDejaVuSansPath);
    const double small = textAdvanceM(font, "the quick brown fox", 1e-3);
    const double large = textAdvanceM(font, "the quick brown fox", 3e-3);
    EXPECT_GT(small, 0.0);
    EXPECT_NEAR(large / small, 3.0, 1e-6); // the scale is a float
    // Longer text is wider.
    EXPECT_GT(textAdvanceM(font, "the quick brown fox jumps", 1e-3), small);
}

TEST(Text, LongLinesAreCutIntoAbuttingChunksThatKeepTheirSize) {
    const Font font(kDejaVuSansPath);
    const double xHeightM = 2e-3;
    const double texelsPerM = 20000.0; // 20 texels/mm: 40 texels of x-height
    const std::string text = "reading glasses are needed for the menu and the medicine label";
    const std::vector<TextLine> lines{{text, xHeightM, texelsPerM}};
    const TextAtlas atlas = buildTextAtlas(font, lines, "test", 1024);
    ASSERT_LE(atlas.texture.width, 1024);
    ASSERT_LE(atlas.texture.height, 1024);
    const TextLineLayout& line = atlas.lines[0];
    ASSERT_GT(line.chunks.size(), 2u); // ~2500 texels of text in a 1024-texel atlas
    EXPECT_NEAR(line.advanceM, textAdvanceM(font, text, xHeightM), 1e-6 * line.advanceM); // float scale
    for (std::size_t i = 0; i + 1 < line.chunks.size(); ++i) {
        EXPECT_DOUBLE_EQ(line.chunks[i].maxM.x, line.chunks[i + 1].minM.x) << "chunks " << i << ", " << i + 1;
        EXPECT_DOUBLE_EQ(line.chunks[i].minM.y, line.chunks[i + 1].minM.y);
    }
    EXPECT_LE(line.chunks.front().minM.x, 0.0);
    EXPECT_GE(line.chunks.back().maxM.x, line.advanceM);
    // Each chunk's texels map 1:1 at the requested density.
    for (const TextChunk& c : line.chunks) {
        const double texelsWide = static_cast<double>(c.uvMax.x - c.uvMin.x) * atlas.texture.width;
        EXPECT_NEAR((c.maxM.x - c.minM.x) * texelsPerM, texelsWide, 1e-3);
        EXPECT_GT(c.uvMin.x, 0.0f);
        EXPECT_LT(c.uvMax.y, 1.0f);
    }
    // Measured back from the texture through the mesh, the x-height is the requested one.
    const Mesh mesh = makeTextLineMesh(line, glm::mat4(1.0f));
    const auto measured = builtin_test::measureXHeightM(mesh, atlas.texture);
    ASSERT_TRUE(measured.has_value());
    EXPECT_NEAR(*measured / xHeightM, 1.0, 0.02) << *measured;
    // The quads span the font's ascent above and descent below the baseline, plus a 2-texel margin.
    const builtin_test::Bounds b = builtin_test::boundsOf(mesh);
    EXPECT_NEAR(b.max.y, line.ascentM + 2.0 / texelsPerM, 1.5 / texelsPerM);
    EXPECT_NEAR(-b.min.y, line.descentM + 2.0 / texelsPerM, 1.5 / texelsPerM);
}

} // namespace
} // namespace eyesim::scene::builtin
