// Test helpers: a temporary folder, file writers, and a minimal glTF 2.0 writer that emits the
// same document as .gltf with a data: URI buffer, .gltf with an external .bin, or .glb.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include "core/error.h"

namespace eyesim::test {

class TempDir {
public:
    TempDir() {
        std::string tmpl = (std::filesystem::temp_directory_path() / "eyesim-scene-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
        path_ = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline std::filesystem::path writeFile(const std::filesystem::path& p, const std::string& text) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

inline std::filesystem::path writeBytes(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return p;
}

inline std::vector<std::uint8_t> readBytes(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Writes `pixels` (width·height·channels values, rows top to bottom) through OIIO.
template <typename T>
void writeImage(const std::filesystem::path& p, int width, int height, int channels, const std::vector<T>& pixels,
                OIIO::TypeDesc type) {
    std::filesystem::create_directories(p.parent_path());
    auto out = OIIO::ImageOutput::create(p.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1); // store the values as given, not un-premultiplied
    ASSERT_TRUE(out->open(p.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(type, pixels.data())) << out->geterror();
    out->close();
}

inline std::string base64(const std::vector<std::uint8_t>& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (unsigned(in[i]) << 16) | (unsigned(in[i + 1]) << 8) | in[i + 2];
        out += {t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
    }
    if (i + 1 == in.size()) {
        const unsigned v = unsigned(in[i]) << 16;
        out += {t[(v >> 18) & 63], t[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
        const unsigned v = (unsigned(in[i]) << 16) | (unsigned(in[i + 1]) << 8);
        out += {t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
    }
    return out;
}

constexpr int kFloat = 5126, kU8 = 5121, kU16 = 5123, kU32 = 5125;

// Builds one binary buffer plus the JSON that describes it.
struct Gltf {
    nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<std::uint8_t> bin;

    template <typename T>
    std::size_t append(const std::vector<T>& values) {
        while (bin.size() % 4) bin.push_back(0);
        const std::size_t offset = bin.size();
        bin.resize(offset + values.size() * sizeof(T));
        std::memcpy(bin.data() + offset, values.data(), values.size() * sizeof(T));
        return offset;
    }
    int view(std::size_t offset, std::size_t length, int stride = 0) {
        nlohmann::json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
        if (stride) v["byteStride"] = stride;
        doc["bufferViews"].push_back(v);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }
    int accessor(int view, std::size_t byteOffset, int componentType, std::size_t count, const char* type) {
        doc["accessors"].push_back({{"bufferView", view}, {"byteOffset", byteOffset}, {"componentType", componentType},
                                    {"count", count}, {"type", type}});
        return static_cast<int>(doc["accessors"].size()) - 1;
    }
    template <typename T>
    int accessorFor(const std::vector<T>& values, int componentType, std::size_t count, const char* type) {
        const std::size_t offset = append(values);
        return accessor(view(offset, values.size() * sizeof(T)), 0, componentType, count, type);
    }
    int mesh(nlohmann::json primitive) {
        doc["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
        return static_cast<int>(doc["meshes"].size()) - 1;
    }
    int node(nlohmann::json n) {
        doc["nodes"].push_back(n);
        return static_cast<int>(doc["nodes"].size()) - 1;
    }
    void scene(std::vector<int> roots) { doc["scenes"] = {{{"nodes", roots}}}; doc["scene"] = 0; }

    [[nodiscard]] nlohmann::json withBuffer(const std::string& uri) const {
        nlohmann::json d = doc;
        d["buffers"] = {{{"byteLength", bin.size()}, {"uri", uri}}};
        return d;
    }
    std::filesystem::path writeEmbedded(const std::filesystem::path& p) const {
        return writeFile(p, withBuffer("data:application/octet-stream;base64," + base64(bin)).dump(1));
    }
    std::filesystem::path writeExternal(const std::filesystem::path& p, const std::string& binName) const {
        writeBytes(p.parent_path() / binName, bin);
        return writeFile(p, withBuffer(binName).dump(1));
    }
    std::filesystem::path writeGlb(const std::filesystem::path& p) const {
        nlohmann::json d = doc;
        d["buffers"] = {{{"byteLength", bin.size()}}};
        std::string json = d.dump();
        while (json.size() % 4) json += ' ';
        std::vector<std::uint8_t> body = bin;
        while (body.size() % 4) body.push_back(0);
        std::vector<std::uint8_t> out;
        auto u32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i))); };
        out.insert(out.end(), {'g', 'l', 'T', 'F'});
        u32(2);
        u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + body.size()));
        u32(static_cast<std::uint32_t>(json.size()));
        u32(0x4E4F534A); // "JSON"
        out.insert(out.end(), json.begin(), json.end());
        u32(static_cast<std::uint32_t>(body.size()));
        u32(0x004E4942); // "BIN\0"
        out.insert(out.end(), body.begin(), body.end());
        return writeBytes(p, out);
    }
};

// Runs `f`, requires an InputError, and returns its message for further checks.
template <typename F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const eyesim::InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
    return {};
}

} // namespace eyesim::test
