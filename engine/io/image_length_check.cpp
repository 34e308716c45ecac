#include "io/image_length_check.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <string_view>
#include <vector>

#include "core/message_text.h"
#include "io/image_format.h"

namespace eyesim::io {
namespace {

constexpr std::uint64_t kPngFirstChunkAt = 8; // after the signature
constexpr std::uint64_t kExrVersionAt = 4;    // after the magic number
constexpr std::uint32_t kExrMultiPartFlag = 1u << 12;
constexpr std::uint64_t kPngMaxChunkLength = 0x7FFFFFFFu; // PNG 5.3: at most 2^31 − 1
// The longest zero-terminated attribute or type name looked for (OpenEXR allows 255 bytes).
constexpr std::size_t kExrMaxNameBytes = 256;

// Reads bytes [offset, offset + out.size()) of the file; false when they are not all there.
using ReadAt = std::function<bool(std::uint64_t offset, std::span<std::uint8_t> out)>;

std::uint32_t be32(const std::uint8_t* b) {
    return static_cast<std::uint32_t>(b[0]) << 24 | static_cast<std::uint32_t>(b[1]) << 16 |
           static_cast<std::uint32_t>(b[2]) << 8 | static_cast<std::uint32_t>(b[3]);
}

std::uint32_t le32(const std::uint8_t* b) {
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
           static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

std::string tooLong(const std::string& what, std::uint64_t at, std::int64_t declared, std::uint64_t after,
                    const char* afterWhat) {
    return what + " at byte " + std::to_string(at) + " declares " + std::to_string(declared) +
           " bytes, but the file has " + std::to_string(after) + " bytes after " + afterWhat;
}

std::string pngProblem(const ReadAt& read, std::uint64_t fileSize) {
    std::uint64_t at = kPngFirstChunkAt;
    std::array<std::uint8_t, 8> head{}; // length, type
    while (at + head.size() <= fileSize && read(at, head)) {
        const std::uint64_t length = be32(head.data());
        const std::string_view type(reinterpret_cast<const char*>(head.data() + 4), 4);
        const std::uint64_t after = fileSize - (at + head.size());
        // The data and the 4-byte CRC must both be in the file.
        if (length > kPngMaxChunkLength || length + 4 > after)
            return tooLong("PNG chunk " + quotedText(type), at, static_cast<std::int64_t>(length), after,
                           "its header (with its 4-byte CRC)");
        if (type == "IEND") return {};
        at += head.size() + length + 4;
    }
    return {};
}

std::string exrProblem(const ReadAt& read, std::uint64_t fileSize) {
    std::array<std::uint8_t, 4> version{};
    if (!read(kExrVersionAt, version)) return {};
    const bool multiPart = (le32(version.data()) & kExrMultiPartFlag) != 0;
    // The zero-terminated string at `at`: its length, or npos when no zero byte is near.
    std::vector<std::uint8_t> window(kExrMaxNameBytes);
    auto stringLength = [&](std::uint64_t at) -> std::size_t {
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(window.size(), fileSize - at));
        if (!read(at, std::span(window).first(n))) return std::string_view::npos;
        const auto zero = std::find(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(n), std::uint8_t{0});
        return zero == window.begin() + static_cast<std::ptrdiff_t>(n) ? std::string_view::npos
                                                                        : static_cast<std::size_t>(zero - window.begin());
    };
    std::uint64_t at = kExrVersionAt + version.size();
    std::array<std::uint8_t, 1> byte{};
    while (at < fileSize && read(at, byte)) {
        // One header: attributes until a zero byte.
        while (byte[0] != 0) {
            const std::size_t nameLength = stringLength(at);
            if (nameLength == std::string_view::npos) return {};
            const std::string name(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(nameLength));
            const std::uint64_t typeAt = at + nameLength + 1;
            if (typeAt >= fileSize) return {};
            const std::size_t typeLength = stringLength(typeAt);
            if (typeLength == std::string_view::npos) return {};
            std::array<std::uint8_t, 4> size{};
            const std::uint64_t sizeAt = typeAt + typeLength + 1;
            if (sizeAt + size.size() > fileSize || !read(sizeAt, size)) return {};
            const auto declared = static_cast<std::int32_t>(le32(size.data()));
            const std::uint64_t after = fileSize - (sizeAt + size.size());
            if (declared < 0 || static_cast<std::uint64_t>(declared) > after)
                return tooLong("OpenEXR header attribute " + quotedText(name), at, declared, after, "its size");
            at = sizeAt + size.size() + static_cast<std::uint64_t>(declared);
            if (at >= fileSize || !read(at, byte)) return {};
        }
        ++at; // the header's closing zero byte
        // A single-part file has one header; a multi-part file's list ends with an empty header.
        if (!multiPart || at >= fileSize || !read(at, byte) || byte[0] == 0) return {};
    }
    return {};
}

std::string lengthProblem(const ReadAt& read, std::uint64_t fileSize) {
    std::array<std::uint8_t, 8> head{};
    if (fileSize < head.size() || !read(0, head)) return {};
    const std::string_view plugin = imagePluginByMagic(head);
    if (plugin == "png") return pngProblem(read, fileSize);
    if (plugin == "openexr") return exrProblem(read, fileSize);
    return {};
}

} // namespace

std::string imageLengthProblem(std::span<const std::uint8_t> bytes) {
    const ReadAt read = [&](std::uint64_t offset, std::span<std::uint8_t> out) {
        if (offset > bytes.size() || out.size() > bytes.size() - offset) return false;
        std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(offset), out.size(), out.begin());
        return true;
    };
    return lengthProblem(read, bytes.size());
}

std::string imageFileLengthProblem(const std::filesystem::path& path) {
    std::error_code ec;
    const std::uintmax_t fileSize = std::filesystem::file_size(path, ec);
    if (ec) return {};
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    const ReadAt read = [&](std::uint64_t offset, std::span<std::uint8_t> out) {
        in.clear();
        in.seekg(static_cast<std::streamoff>(offset));
        return static_cast<bool>(in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size())));
    };
    return lengthProblem(read, fileSize);
}

} // namespace eyesim::io
