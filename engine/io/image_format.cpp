#include "io/image_format.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <initializer_list>

#include <OpenImageIO/strutil.h>

namespace eyesim::io {

std::string_view imagePluginByMagic(std::span<const std::uint8_t> b) {
    auto starts = [&](std::initializer_list<std::uint8_t> magic) {
        return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
    };
    if (starts({0x89, 'P', 'N', 'G'})) return "png";
    if (starts({0xFF, 0xD8, 0xFF})) return "jpeg";
    if (starts({'B', 'M'})) return "bmp";
    // Classic and BigTIFF, either byte order.
    if (starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42}) || starts({'I', 'I', 43, 0}) || starts({'M', 'M', 0, 43}))
        return "tiff";
    if (starts({0x76, 0x2F, 0x31, 0x01})) return "openexr";
    return {};
}

std::string_view imagePluginForFile(const std::filesystem::path& path) {
    std::array<std::uint8_t, 8> head{};
    std::ifstream file(path, std::ios::binary);
    if (!file) return {};
    file.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    const auto got = std::span(head).first(static_cast<std::size_t>(file.gcount()));
    if (const std::string_view plugin = imagePluginByMagic(got); !plugin.empty()) return plugin;
    if (got.size() >= 2 && got[0] == '#' && got[1] == '?') return "hdr";
    if (OIIO::Strutil::iequals(path.extension().string(), ".tga")) return "targa";
    return {};
}

} // namespace eyesim::io
