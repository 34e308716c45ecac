#include "scene/import_util.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>

#include "core/error.h"

namespace eyesim::scene {

void requireRegularFile(const std::filesystem::path& file) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) throw InputError(file.string() + ": no such file");
    if (!std::filesystem::is_regular_file(status)) throw InputError(file.string() + ": not a regular file");
}

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& file, std::uintmax_t maxBytes) {
    requireRegularFile(file);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(file.string() + ": cannot read: " + ec.message());
    if (size > maxBytes)
        throw InputError(file.string() + ": is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes));
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(file.string() + ": cannot open for reading");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), f.get());
    if (got != bytes.size()) throw InputError(file.string() + ": read " + std::to_string(got) + " of " + std::to_string(size) + " bytes");
    return bytes;
}

std::string readFileText(const std::filesystem::path& file, std::uintmax_t maxBytes) {
    const std::vector<std::uint8_t> bytes = readFileBytes(file, maxBytes);
    return {bytes.begin(), bytes.end()};
}

std::string percentDecode(std::string_view uri) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            const int hi = hex(uri[i + 1]), lo = hex(uri[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out.push_back(static_cast<char>(hi * 16 + lo));
                i += 2;
                continue;
            }
        }
        out.push_back(uri[i]);
    }
    return out;
}

std::string lowerExtension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace eyesim::scene
