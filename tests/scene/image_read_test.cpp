// Image reading: 8/16-bit and float inputs to RGBA8 sRGB (IEC 61966-2-1 encode for linear
// float), channel expansion, in-memory decoding, and refusal of missing, undecodable,
// truncated or oversized files (the size from the header, before pixels are allocated), and
// of PNG chunks and OpenEXR attributes whose declared lengths run past the end of the file
// (io/image_length_check.h), and in-memory files whose tables point past their end
// (io/memory_reader.h).
#include <algorithm>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include "io/image_length_check.h"
#include "io/image_read.h"
#include "io/memory_reader.h"
#include "test_files.h"

namespace eyesim::io {
namespace {

using test::inputErrorOf;
using test::TempDir;

TEST(ImageRead, EightBitRgbIsCopiedWithOpaqueAlpha) {
    TempDir dir;
    const auto p = dir / "rgb.png";
    test::writeImage(p, 2, 2, 3, std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 250, 251, 252}, OIIO::TypeDesc::UINT8);
    const io::Image8 t = readImage(p);
    EXPECT_EQ(t.name, p.string());
    EXPECT_EQ(t.width, 2);
    EXPECT_EQ(t.height, 2);
    EXPECT_EQ(t.rgba, (std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 250, 251, 252, 255}));
}

TEST(ImageRead, GreyAndGreyAlphaExpand) {
    TempDir dir;
    test::writeImage(dir / "g.png", 2, 1, 1, std::vector<std::uint8_t>{0, 200}, OIIO::TypeDesc::UINT8);
    EXPECT_EQ(readImage(dir / "g.png").rgba, (std::vector<std::uint8_t>{0, 0, 0, 255, 200, 200, 200, 255}));
    test::writeImage(dir / "ga.png", 1, 1, 2, std::vector<std::uint8_t>{90, 30}, OIIO::TypeDesc::UINT8);
    EXPECT_EQ(readImage(dir / "ga.png").rgba, (std::vector<std::uint8_t>{90, 90, 90, 30}));
}

TEST(ImageRead, SixteenBitIsRescaled) {
    TempDir dir;
    // 65535 → 255, 32768 → 32768/65535·255 = 127.50 → 128, 257 → 1 (257 = 65535/255).
    test::writeImage(dir / "16.png", 1, 1, 4, std::vector<std::uint16_t>{65535, 32768, 257, 0}, OIIO::TypeDesc::UINT16);
    EXPECT_EQ(readImage(dir / "16.png").rgba, (std::vector<std::uint8_t>{255, 128, 1, 0}));
}

TEST(ImageRead, FloatIsLinearAndSrgbEncoded) {
    TempDir dir;
    // sRGB encode: 0.5 → 1.055·0.5^(1/2.4) − 0.055 = 0.7354 → 188; 0.0031308 → 12.92·x = 0.04045
    // → 10; values above 1 clamp to 255, below 0 to 0. Alpha stays linear: 0.5 → 128.
    test::writeImage(dir / "f.exr", 2, 1, 4, std::vector<float>{0.5f, 0.0031308f, 2.0f, 0.5f, -1.0f, 1.0f, 0.0f, 1.0f},
                     OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(readImage(dir / "f.exr").rgba, (std::vector<std::uint8_t>{188, 10, 255, 128, 0, 255, 0, 255}));
}

TEST(ImageRead, FromMemoryMatchesFromFile) {
    TempDir dir;
    std::vector<std::uint8_t> px(16 * 8 * 3);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i * 37);
    test::writeImage(dir / "m.png", 16, 8, 3, px, OIIO::TypeDesc::UINT8);
    const std::vector<std::uint8_t> bytes = test::readBytes(dir / "m.png");
    const io::Image8 a = readImage(dir / "m.png");
    const io::Image8 b = readImageFromMemory(bytes, "embedded", "image/png");
    const io::Image8 c = readImageFromMemory(bytes, "embedded", ""); // sniffed from the bytes
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.rgba, c.rgba);
    EXPECT_EQ(b.name, "embedded");
}

// Each supported format is read by its own decoder, recognised by its magic number (TGA, which
// has none, by its extension), and an image in memory decodes as the same file does.
TEST(ImageRead, EachFormatByItsOwnDecoder) {
    TempDir dir;
    std::vector<std::uint8_t> px(4 * 2 * 3);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(20 + i * 9);
    for (const char* file : {"a.png", "a.bmp", "a.tif", "a.tga"}) {
        test::writeImage(dir / file, 4, 2, 3, px, OIIO::TypeDesc::UINT8);
        const io::Image8 t = readImage(dir / file);
        ASSERT_EQ(t.rgba.size(), 4u * 2u * 4u) << file;
        for (std::size_t i = 0; i < 8; ++i)
            for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(t.rgba[i * 4 + c], px[i * 3 + c]) << file << " pixel " << i;
    }
    // Float formats: linear 0.5 → sRGB 188 (IEC 61966-2-1), as FloatIsLinearAndSrgbEncoded.
    for (const char* file : {"f.exr", "f.hdr"}) {
        test::writeImage(dir / file, 1, 1, 3, std::vector<float>{0.5f, 0.5f, 0.5f}, OIIO::TypeDesc::FLOAT);
        EXPECT_EQ(readImage(dir / file).rgba, (std::vector<std::uint8_t>{188, 188, 188, 255})) << file;
    }
    // The bytes decide, not the name: a PNG named .dat or .tga is read as PNG.
    const std::vector<std::uint8_t> png = test::readBytes(dir / "a.png");
    EXPECT_EQ(readImage(test::writeBytes(dir / "png.dat", png)).rgba, readImage(dir / "a.png").rgba);
    EXPECT_EQ(readImage(test::writeBytes(dir / "png.tga", png)).rgba, readImage(dir / "a.png").rgba);
    // From memory: the formats with a magic number.
    test::writeImage(dir / "a.jpg", 4, 2, 3, px, OIIO::TypeDesc::UINT8);
    for (const char* file : {"a.png", "a.jpg", "a.bmp", "a.tif", "f.exr"})
        EXPECT_EQ(readImageFromMemory(test::readBytes(dir / file), "blob").rgba, readImage(dir / file).rgba) << file;
    // A JPEG labelled image/png (as some glTF exporters write) is still read as the JPEG it is.
    EXPECT_EQ(readImageFromMemory(test::readBytes(dir / "a.jpg"), "blob", "image/png").rgba, readImage(dir / "a.jpg").rgba);
    EXPECT_EQ(inputErrorOf([&] { (void)readImageFromMemory(test::readBytes(dir / "a.tga"), "blob"); }),
              "blob: unrecognised image encoding; PNG, JPEG, BMP, TIFF and OpenEXR are supported");
}

// A PNG whose header claims `width`×`height` RGBA8, followed by a junk IDAT: enough for OIIO
// to open it and report its size, not to decode it.
std::vector<std::uint8_t> pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
    auto crc32 = [](const std::uint8_t* p, std::size_t n) {
        std::uint32_t c = 0xFFFFFFFFu;
        for (std::size_t i = 0; i < n; ++i) {
            c ^= p[i];
            for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
        }
        return c ^ 0xFFFFFFFFu;
    };
    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    auto be32 = [&](std::vector<std::uint8_t>& v, std::uint32_t x) {
        for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
    };
    auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
        be32(out, static_cast<std::uint32_t>(data.size()));
        std::vector<std::uint8_t> body(type, type + 4);
        body.insert(body.end(), data.begin(), data.end());
        out.insert(out.end(), body.begin(), body.end());
        be32(out, crc32(body.data(), body.size()));
    };
    std::vector<std::uint8_t> ihdr;
    be32(ihdr, width);
    be32(ihdr, height);
    ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0}); // 8-bit RGBA, deflate, no filter, no interlace
    chunk("IHDR", ihdr);
    chunk("IDAT", {1, 2, 3, 4});
    chunk("IEND", {});
    return out;
}

TEST(ImageReadErrors, OversizedImagesAreRefusedFromTheHeader) {
    TempDir dir;
    const auto wide = test::writeBytes(dir / "wide.png", pngHeaderOnly(16385, 1));
    EXPECT_NE(inputErrorOf([&] { (void)readImage(wide); }).find("wide.png: 16385×1 px is larger than the 16384×16384 limit"),
              std::string::npos);
    // 16384 × 4097 × 4 bytes = 268 500 992 > 256 MiB.
    const auto big = test::writeBytes(dir / "big.png", pngHeaderOnly(16384, 4097));
    EXPECT_NE(inputErrorOf([&] { (void)readImage(big); }).find("big.png: 16384×4097 px decodes to 268500992 bytes of RGBA8, over the 268435456-byte (256 MiB) limit"),
              std::string::npos);
}

TEST(ImageReadErrors, MissingUndecodableAndTruncated) {
    TempDir dir;
    EXPECT_NE(inputErrorOf([&] { (void)readImage(dir / "none.png"); }).find("none.png: no such file"), std::string::npos);
    // Junk under an image's name: no plugin is asked to try it.
    const auto junk = test::writeFile(dir / "junk.png", "this is not an image");
    EXPECT_EQ(inputErrorOf([&] { (void)readImage(junk); }),
              junk.string() + ": unrecognised image format; PNG, JPEG, BMP, TIFF, OpenEXR, Radiance HDR and TGA (.tga) are supported");

    // A real PNG cut in half: the header opens, the pixels do not decode.
    std::vector<std::uint8_t> px(64 * 64 * 3);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
    test::writeImage(dir / "full.png", 64, 64, 3, px, OIIO::TypeDesc::UINT8);
    std::vector<std::uint8_t> bytes = test::readBytes(dir / "full.png");
    bytes.resize(bytes.size() / 2);
    const auto cut = test::writeBytes(dir / "cut.png", bytes);
    const std::string c = inputErrorOf([&] { (void)readImage(cut); });
    EXPECT_NE(c.find("cut.png: "), std::string::npos) << c;

    EXPECT_NE(inputErrorOf([&] { (void)readImageFromMemory(std::vector<std::uint8_t>{1, 2, 3}, "blob"); })
                  .find("blob: unrecognised image encoding"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { (void)readImageFromMemory(std::vector<std::uint8_t>{}, "blob"); }).find("blob: image data is empty"),
              std::string::npos);
}

// A block declaring more bytes than the file holds is refused before the decoder reads it:
// OpenEXR 3.1 and libpng 1.6 would allocate and read the declared size first (seconds and GBs
// for a 2 GB claim). The length fields are found here from the published formats.
std::vector<std::uint8_t> withBe32(std::vector<std::uint8_t> bytes, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
    return bytes;
}
std::vector<std::uint8_t> withLe32(std::vector<std::uint8_t> bytes, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
    return bytes;
}
std::uint32_t le32At(const std::vector<std::uint8_t>& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | bytes[at + static_cast<std::size_t>(i)];
    return v;
}
std::size_t find(const std::vector<std::uint8_t>& bytes, const std::string& key) {
    const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
    return at == bytes.end() ? std::string::npos : static_cast<std::size_t>(at - bytes.begin());
}

TEST(ImageReadErrors, ExrAttributeLongerThanTheFileIsRefused) {
    TempDir dir;
    test::writeImage(dir / "ok.exr", 4, 2, 4, std::vector<float>(4 * 2 * 4, 0.25f), OIIO::TypeDesc::FLOAT);
    const std::vector<std::uint8_t> good = test::readBytes(dir / "ok.exr");
    EXPECT_EQ(imageLengthProblem(good), "");
    EXPECT_EQ(imageFileLengthProblem(dir / "ok.exr"), "");

    // An attribute: its name, its type name, a 32-bit little-endian size, the value.
    const std::string key = std::string("channels") + '\0' + "chlist" + '\0';
    const std::size_t nameAt = find(good, key);
    ASSERT_NE(nameAt, std::string::npos);
    const std::size_t sizeAt = nameAt + key.size();
    const std::size_t after = good.size() - (sizeAt + 4);
    const std::string tooLong = "OpenEXR header attribute \"channels\" at byte " + std::to_string(nameAt) +
                                " declares 2147483632 bytes, but the file has " + std::to_string(after) +
                                " bytes after its size";
    const auto longFile = test::writeBytes(dir / "long.exr", withLe32(good, sizeAt, 0x7FFFFFF0u));
    EXPECT_EQ(inputErrorOf([&] { (void)readImage(longFile); }), longFile.string() + ": cannot read image: " + tooLong);
    EXPECT_EQ(inputErrorOf([&] { (void)readImageFromMemory(withLe32(good, sizeAt, 0x7FFFFFF0u), "blob"); }),
              "blob: cannot decode image: " + tooLong);
    // One byte more than the file holds is refused; exactly what it holds passes this check.
    EXPECT_NE(imageLengthProblem(withLe32(good, sizeAt, static_cast<std::uint32_t>(after + 1))), "");
    EXPECT_EQ(imageLengthProblem(withLe32(good, sizeAt, static_cast<std::uint32_t>(after))), "");
    EXPECT_NE(imageLengthProblem(withLe32(good, sizeAt, 0xFFFFFFFFu)).find("declares -1 bytes"), std::string::npos);
}

// A multi-part OpenEXR file (version bit 12) has one header per part, each with its own
// attributes: the second part's are checked too. Its "channels" attribute is the second one in
// the file.
TEST(ImageReadErrors, ExrSecondPartAttributeLongerThanTheFileIsRefused) {
    TempDir dir;
    const auto path = dir / "two.exr";
    {
        auto out = OIIO::ImageOutput::create(path.string());
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->supports("multiimage"));
        OIIO::ImageSpec specs[2] = {OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT), OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT)};
        specs[0].attribute("oiio:subimagename", "a");
        specs[1].attribute("oiio:subimagename", "b");
        const std::vector<float> px(2 * 2 * 3, 0.5f);
        ASSERT_TRUE(out->open(path.string(), 2, specs)) << out->geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
        ASSERT_TRUE(out->open(path.string(), specs[1], OIIO::ImageOutput::AppendSubimage)) << out->geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
        out->close();
    }
    const std::vector<std::uint8_t> good = test::readBytes(path);
    ASSERT_NE(le32At(good, 4) & (1u << 12), 0u) << "not written as multi-part";
    EXPECT_EQ(imageLengthProblem(good), "");
    const std::string key = std::string("channels") + '\0' + "chlist" + '\0';
    const std::size_t first = find(good, key);
    ASSERT_NE(first, std::string::npos);
    const auto second = std::search(good.begin() + static_cast<std::ptrdiff_t>(first + 1), good.end(), key.begin(), key.end());
    ASSERT_NE(second, good.end());
    const auto nameAt = static_cast<std::size_t>(second - good.begin());
    const std::string problem = imageLengthProblem(withLe32(good, nameAt + key.size(), 0x7FFFFFF0u));
    EXPECT_EQ(problem.rfind("OpenEXR header attribute \"channels\" at byte " + std::to_string(nameAt) + " declares 2147483632", 0), 0u)
        << problem;
}

TEST(ImageReadErrors, PngChunkLongerThanTheFileIsRefused) {
    TempDir dir;
    std::vector<std::uint8_t> px(8 * 8 * 3, 90);
    test::writeImage(dir / "ok.png", 8, 8, 3, px, OIIO::TypeDesc::UINT8);
    const std::vector<std::uint8_t> good = test::readBytes(dir / "ok.png");
    EXPECT_EQ(imageLengthProblem(good), "");
    EXPECT_EQ(imageFileLengthProblem(dir / "ok.png"), "");

    // A chunk: a 32-bit big-endian length, the type, the data, a CRC. The IDAT's length field
    // is the 4 bytes before its type.
    const std::size_t typeAt = find(good, "IDAT");
    ASSERT_NE(typeAt, std::string::npos);
    const std::size_t lengthAt = typeAt - 4;
    const std::size_t after = good.size() - (lengthAt + 8);
    const std::string tooLong = "PNG chunk \"IDAT\" at byte " + std::to_string(lengthAt) +
                                " declares 1862271040 bytes, but the file has " + std::to_string(after) +
                                " bytes after its header (with its 4-byte CRC)";
    const auto longFile = test::writeBytes(dir / "long.png", withBe32(good, lengthAt, 0x6F000040u));
    EXPECT_EQ(inputErrorOf([&] { (void)readImage(longFile); }), longFile.string() + ": cannot read image: " + tooLong);
    EXPECT_EQ(inputErrorOf([&] { (void)readImageFromMemory(withBe32(good, lengthAt, 0x6F000040u), "blob"); }),
              "blob: cannot decode image: " + tooLong);
    // Data and CRC must fit: length = after − 4 fits exactly, one more does not; over 2^31 − 1
    // is refused whatever the file size (PNG's limit).
    EXPECT_EQ(imageLengthProblem(withBe32(good, lengthAt, static_cast<std::uint32_t>(after - 4))), "");
    EXPECT_NE(imageLengthProblem(withBe32(good, lengthAt, static_cast<std::uint32_t>(after - 3))), "");
    EXPECT_NE(imageLengthProblem(withBe32(good, lengthAt, 0x80000000u)).find("declares 2147483648 bytes"), std::string::npos);
    // Other formats are the decoder's business.
    EXPECT_EQ(imageLengthProblem(std::vector<std::uint8_t>{'B', 'M', 0, 0, 0, 0, 0, 0, 0, 0}), "");
}

// Reads of an in-memory file stop at its end, wherever they start (OpenImageIO 2.4's own
// IOMemReader copies from beyond the buffer for an offset past the end).
TEST(ImageReadErrors, MemoryReaderNeverReadsPastTheEnd) {
    const std::vector<std::uint8_t> bytes{1, 2, 3, 4, 5};
    MemoryReader reader(bytes);
    std::vector<std::uint8_t> out(8, 0xEE);
    EXPECT_EQ(reader.pread(out.data(), 8, 3), 2u);
    EXPECT_EQ(out[0], 4);
    EXPECT_EQ(out[1], 5);
    EXPECT_EQ(out[2], 0xEE);
    EXPECT_EQ(reader.pread(out.data(), 8, 5), 0u);
    EXPECT_EQ(reader.pread(out.data(), 8, 1 << 30), 0u);
    EXPECT_EQ(reader.pread(out.data(), 8, -1), 0u);
    EXPECT_TRUE(reader.seek(4));
    EXPECT_EQ(reader.read(out.data(), 8), 1u);
    EXPECT_EQ(out[0], 5);
    EXPECT_EQ(reader.tell(), 5);
    EXPECT_EQ(reader.read(out.data(), 8), 0u);
    EXPECT_TRUE(reader.seek(100));
    EXPECT_EQ(reader.read(out.data(), 8), 0u);
}

// An OpenEXR file whose chunk offset points outside it is refused, from memory as from disk.
// With one chunk (4 × 2 px, 16-row ZIP blocks) the offset table is one 64-bit little-endian
// entry that points just past itself: found here by that property.
TEST(ImageReadErrors, ExrChunkOffsetPastTheEndIsRefused) {
    TempDir dir;
    test::writeImage(dir / "ok.exr", 4, 2, 4, std::vector<float>(4 * 2 * 4, 0.25f), OIIO::TypeDesc::FLOAT);
    std::vector<std::uint8_t> bytes = test::readBytes(dir / "ok.exr");
    auto le64 = [&](std::size_t at) {
        std::uint64_t v = 0;
        for (int i = 7; i >= 0; --i) v = v << 8 | bytes[at + static_cast<std::size_t>(i)];
        return v;
    };
    std::size_t table = 0;
    for (std::size_t at = 8; at + 8 <= bytes.size() && table == 0; ++at)
        if (le64(at) == at + 8) table = at;
    ASSERT_NE(table, 0u);
    // 256 MiB on, then −1 (the fuzzer's find: OpenEXR then reads at offset −1).
    for (const std::uint64_t offset : {std::uint64_t{1} << 28, ~std::uint64_t{0}}) {
        for (int i = 0; i < 8; ++i) bytes[table + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(offset >> (8 * i));
        const std::string fromMemory = inputErrorOf([&] { (void)readImageFromMemory(bytes, "blob"); });
        EXPECT_EQ(fromMemory.rfind("blob: cannot decode", 0), 0u) << fromMemory;
        const auto file = test::writeBytes(dir / "far.exr", bytes);
        const std::string fromFile = inputErrorOf([&] { (void)readImage(file); });
        EXPECT_EQ(fromFile.rfind(file.string() + ": cannot", 0), 0u) << fromFile;
    }
}

} // namespace
} // namespace eyesim::io
