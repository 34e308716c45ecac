#include "io/image_read.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <string_view>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "core/message_text.h"
#include "io/image_format.h"
#include "io/image_length_check.h"
#include "io/memory_reader.h"
#include "io/quiet_stderr.h"

namespace eyesim::io {
namespace {

// sRGB encoding of a linear value in [0, 1] (IEC 61966-2-1).
float encodeSrgb(float linear) {
    return linear <= 0.0031308f ? 12.92f * linear
                                : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float decodeSrgb(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

std::uint8_t toByte(float encoded) {
    if (!(encoded > 0.0f)) return 0; // also NaN
    if (encoded >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

std::string oiioReason(const OIIO::ImageInput* in) {
    std::string reason = in ? in->geterror() : OIIO::geterror();
    if (reason.empty()) reason = OIIO::geterror();
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) reason.pop_back();
    // OIIO stacks several lines ("Read error: ...\nPNG read error: ..."): one line here.
    for (std::size_t at = reason.find('\n'); at != std::string::npos; at = reason.find('\n', at)) reason.replace(at, 1, "; ");
    return reason.empty() ? std::string("unknown decoder error") : reason;
}

// Decodes an opened image into RGBA8 sRGB, a band of rows at a time so that at most a few MiB
// of float staging memory is used whatever the image size.
Image8 decode(OIIO::ImageInput& in, const std::string& name, int maxSide) {
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.deep) throw InputError(name + ": deep images are not supported");
    if (spec.depth > 1) throw InputError(name + ": volume images (depth " + std::to_string(spec.depth) + ") are not supported");
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(name + ": image has no pixels (" + std::to_string(spec.width) + "×" +
                         std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) + " channels)");
    if (spec.width > kMaxImageDimensionPx || spec.height > kMaxImageDimensionPx)
        throw InputError(name + ": " + std::to_string(spec.width) + "×" + std::to_string(spec.height) +
                         " px is larger than the " + std::to_string(kMaxImageDimensionPx) + "×" +
                         std::to_string(kMaxImageDimensionPx) + " limit");
    const std::size_t w = static_cast<std::size_t>(spec.width);
    const std::size_t h = static_cast<std::size_t>(spec.height);
    if (w * h * 4 > kMaxImageDecodedBytes)
        throw InputError(name + ": " + std::to_string(spec.width) + "×" + std::to_string(spec.height) +
                         " px decodes to " + std::to_string(w * h * 4) + " bytes of RGBA8, over the " +
                         std::to_string(kMaxImageDecodedBytes) + "-byte (" + std::to_string(kMaxImageDecodedBytes >> 20) +
                         " MiB) limit");

    const int channels = std::min(spec.nchannels, 4);
    // Floating-point files hold linear values unless they say otherwise; integer files are
    // display-encoded (sRGB) by convention.
    const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    const bool linearInput = spec.format.is_floating_point() && !OIIO::Strutil::iequals(colorSpace, "sRGB");

    // Output size: the file's, or scaled down to fit maxSide × maxSide (aspect ratio kept).
    const int biggest = std::max(spec.width, spec.height);
    const bool scaled = biggest > maxSide;
    const double scale = scaled ? static_cast<double>(maxSide) / biggest : 1.0;
    const std::size_t ow = scaled ? static_cast<std::size_t>(std::clamp<long>(std::lround(spec.width * scale), 1, maxSide)) : w;
    const std::size_t oh = scaled ? static_cast<std::size_t>(std::clamp<long>(std::lround(spec.height * scale), 1, maxSide)) : h;

    Image8 tex;
    tex.name = name;
    tex.width = static_cast<int>(ow);
    tex.height = static_cast<int>(oh);
    if (scaled) {
        tex.fileWidth = spec.width;
        tex.fileHeight = spec.height;
    }
    tex.rgba.resize(ow * oh * 4);

    // One source pixel (as read) → straight RGBA; colour encoded the way the output stores it.
    auto pixel = [&](const float* px, float rgba[4]) {
        switch (channels) {
        case 1: rgba[0] = rgba[1] = rgba[2] = px[0]; rgba[3] = 1.0f; break;
        case 2: rgba[0] = rgba[1] = rgba[2] = px[0]; rgba[3] = px[1]; break;
        case 3: rgba[0] = px[0]; rgba[1] = px[1]; rgba[2] = px[2]; rgba[3] = 1.0f; break;
        default: std::memcpy(rgba, px, 4 * sizeof(float)); break;
        }
    };
    auto clamp01 = [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f); };
    // 8-bit files (most PNG and JPEG) hold k / 255 exactly: their sRGB decode is a table look-up.
    const bool eightBit = spec.format == OIIO::TypeDesc::UINT8;
    static const std::array<float, 256> kDecode8 = [] {
        std::array<float, 256> lut{};
        for (int i = 0; i < 256; ++i) lut[static_cast<std::size_t>(i)] = decodeSrgb(static_cast<float>(i) / 255.0f);
        return lut;
    }();
    auto toLinear = [&](float v) {
        if (linearInput) return clamp01(v);
        return eightBit ? kDecode8[static_cast<std::size_t>(std::lround(clamp01(v) * 255.0f))] : decodeSrgb(clamp01(v));
    };

    // Downsampling is an area average in linear light: each source pixel covers [x·s, (x+1)·s)
    // of the output (s = ow / w < 1), so it adds to at most two output columns and two rows with
    // the lengths of its overlaps as weights. Two output rows accumulate at a time.
    struct Split {
        std::size_t first;
        float w0, w1; // weights in output column/row `first` and `first + 1`
    };
    auto splits = [](std::size_t from, std::size_t to) {
        std::vector<Split> out(from);
        const double s = static_cast<double>(to) / static_cast<double>(from);
        for (std::size_t i = 0; i < from; ++i) {
            const double a = static_cast<double>(i) * s, b = static_cast<double>(i + 1) * s;
            const auto first = std::min(static_cast<std::size_t>(a), to - 1);
            const double edge = static_cast<double>(first + 1);
            out[i] = b <= edge || first + 1 >= to ? Split{first, static_cast<float>(b - a), 0.0f}
                                                   : Split{first, static_cast<float>(edge - a), static_cast<float>(b - edge)};
        }
        return out;
    };
    std::vector<Split> columns, rows;
    std::vector<float> acc[2]; // output rows `accRow` and `accRow + 1`, linear RGBA × weight
    std::size_t accRow = 0;
    auto flush = [&](std::size_t row) { // writes output row `row` from acc[0] and shifts acc
        // The overlaps inside one output pixel add up to 1 in each direction: acc holds the mean.
        std::uint8_t* out = &tex.rgba[row * ow * 4];
        for (std::size_t i = 0; i < ow * 4; ++i) {
            const float v = std::clamp(acc[0][i], 0.0f, 1.0f);
            out[i] = toByte(i % 4 == 3 ? v : encodeSrgb(v));
        }
        std::swap(acc[0], acc[1]);
        std::fill(acc[1].begin(), acc[1].end(), 0.0f);
    };
    if (scaled) {
        columns = splits(w, ow);
        rows = splits(h, oh);
        acc[0].assign(ow * 4, 0.0f);
        acc[1].assign(ow * 4, 0.0f);
    }

    // At most 4 MiB of float rows at a time, and never more rows than the image has.
    const std::size_t bandRows = std::clamp<std::size_t>((std::size_t{4} << 20) / (w * 4 * sizeof(float)), 1, h);
    std::vector<float> band(bandRows * w * static_cast<std::size_t>(channels));
    for (std::size_t y0 = 0; y0 < h; y0 += bandRows) {
        const std::size_t count = std::min(bandRows, h - y0);
        const int ybegin = spec.y + static_cast<int>(y0);
        if (!in.read_scanlines(0, 0, ybegin, ybegin + static_cast<int>(count), spec.z, 0, channels,
                               OIIO::TypeDesc::FLOAT, band.data()))
            throw InputError(name + ": cannot decode: " + escapeText(oiioReason(&in), 400));
        for (std::size_t r = 0; r < count; ++r) {
            const std::size_t y = y0 + r;
            const float* line = &band[r * w * static_cast<std::size_t>(channels)];
            if (!scaled) {
                for (std::size_t x = 0; x < w; ++x) {
                    float rgba[4];
                    pixel(line + x * static_cast<std::size_t>(channels), rgba);
                    std::uint8_t* out = &tex.rgba[(y * w + x) * 4];
                    for (int c = 0; c < 3; ++c) out[c] = toByte(linearInput ? encodeSrgb(clamp01(rgba[c])) : rgba[c]);
                    out[3] = toByte(rgba[3]); // alpha is linear in every format
                }
                continue;
            }
            const Split& ry = rows[y];
            while (accRow < ry.first) flush(accRow++);
            for (std::size_t x = 0; x < w; ++x) {
                float rgba[4];
                pixel(line + x * static_cast<std::size_t>(channels), rgba);
                for (int c = 0; c < 3; ++c) rgba[c] = toLinear(rgba[c]);
                rgba[3] = clamp01(rgba[3]);
                const Split& cx = columns[x];
                for (int k = 0; k < 2; ++k) {
                    const float wy = k == 0 ? ry.w0 : ry.w1;
                    if (wy == 0.0f) continue;
                    float* a = acc[k].data();
                    for (int c = 0; c < 4; ++c) {
                        a[cx.first * 4 + static_cast<std::size_t>(c)] += rgba[c] * wy * cx.w0;
                        if (cx.w1 > 0.0f) a[(cx.first + 1) * 4 + static_cast<std::size_t>(c)] += rgba[c] * wy * cx.w1;
                    }
                }
            }
        }
    }
    if (scaled)
        while (accRow < oh) flush(accRow++);
    return tex;
}

// Colour as stored in the file: OIIO would otherwise premultiply by alpha on reading (PNG,
// TGA, ...), while textures here keep straight (unassociated) alpha.
OIIO::ImageSpec readConfig() {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

// Opens an image with one plugin (no fallback to the others); throws InputError
// "PREFIX: reason" when the plugin cannot open it.
std::unique_ptr<OIIO::ImageInput> openWith(std::string_view plugin, const std::string& openName,
                                           const OIIO::ImageSpec& config, OIIO::Filesystem::IOProxy* proxy,
                                           const std::string& prefix) {
    auto in = OIIO::ImageInput::create(plugin, false, &config, proxy);
    if (!in) throw InputError(prefix + escapeText(oiioReason(nullptr), 400));
    if (proxy != nullptr && !in->set_ioproxy(proxy))
        throw InputError(prefix + "the " + std::string(plugin) + " decoder cannot read from memory");
    OIIO::ImageSpec spec;
    if (!in->open(openName, spec, config)) throw InputError(prefix + escapeText(oiioReason(in.get()), 400));
    return in;
}

} // namespace

Image8 readImage(const std::filesystem::path& path, int maxSidePx) {
    const std::string name = escapeText(path.string());
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(name + ": no such file");
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": not a regular file");
    if (!std::ifstream(path, std::ios::binary)) throw InputError(name + ": cannot open for reading");
    const std::string_view plugin = imagePluginForFile(path);
    if (plugin.empty()) throw InputError(name + ": unrecognised image format; " + kFileImageFormats);
    if (const std::string problem = imageFileLengthProblem(path); !problem.empty())
        throw InputError(name + ": cannot read image: " + problem);
    const OIIO::ImageSpec config = readConfig();
    const QuietStderr quiet;
    const auto in = openWith(plugin, path.string(), config, nullptr, name + ": cannot read image: ");
    return decode(*in, name, maxSidePx);
}

Image8 readImageFromMemory(std::span<const std::uint8_t> bytes, const std::string& name,
                                   const std::string& mimeType, int maxSidePx) {
    if (bytes.empty()) throw InputError(name + ": image data is empty");
    // The bytes decide where they say (glTF files in the wild name JPEGs image/png); the MIME
    // type picks the decoder of bytes with no known magic number, which then gives its reason.
    std::string_view plugin = imagePluginByMagic(bytes);
    if (plugin.empty()) plugin = mimeType == "image/png" ? "png" : mimeType == "image/jpeg" ? "jpeg" : "";
    if (plugin.empty())
        throw InputError(name + ": unrecognised image encoding" +
                         (mimeType.empty() ? std::string() : " (mimeType " + quotedText(mimeType) + ")") + "; " +
                         kMemoryImageFormats);
    if (const std::string problem = imageLengthProblem(bytes); !problem.empty())
        throw InputError(name + ": cannot decode image: " + problem);
    MemoryReader reader(bytes);
    OIIO::ImageSpec config = readConfig();
    // With a config, OIIO's decoders take the proxy from the config rather than the argument.
    void* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    const QuietStderr quiet;
    const auto in = openWith(plugin, "memory", config, &reader, name + ": cannot decode image: ");
    return decode(*in, name, maxSidePx);
}

} // namespace eyesim::io
