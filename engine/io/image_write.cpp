#include "io/image_write.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "core/field_error.h"
#include "io/image_format.h"
#include "io/image_length_check.h"

namespace eyesim::io {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// `.NAME.tmp-PID` beside the destination: same folder, so the final rename is atomic.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
    std::string name(1, '.');
    name.append(path.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
    std::filesystem::path tmp = path;
    tmp.replace_filename(name);
    return tmp;
}

// Removes the temporary file on every exit path unless the write was committed.
class TemporaryFile {
public:
    explicit TemporaryFile(std::filesystem::path path) : path_(std::move(path)) {}
    ~TemporaryFile() {
        if (!committed_) {
            std::error_code ignored;
            std::filesystem::remove(path_, ignored);
        }
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::filesystem::path& path() const { return path_; }
    void commitTo(const std::filesystem::path& destination) {
        std::error_code ec;
        std::filesystem::rename(path_, destination, ec);
        if (ec) throw InputError("cannot write '" + destination.string() + "': " + ec.message());
        committed_ = true;
    }

private:
    std::filesystem::path path_;
    bool committed_ = false;
};

void writeImage(const std::filesystem::path& path, int width, int height, OIIO::TypeDesc type,
                const void* rgba, std::size_t elementBytes, std::size_t elementCount,
                const ImageMetadata& metadata) {
    if (width <= 0 || height <= 0 ||
        elementCount != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
        throw std::invalid_argument("writeImage: pixel buffer does not hold " + std::to_string(width) + "x" +
                                    std::to_string(height) + " RGBA pixels");
    const ImageFileFormat format = imageFormatForPath(path);
    checkOutputPathWritable(path);

    // Create the writer from the destination's name (the format follows its extension) and
    // open the temporary file with it.
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) throw InputError("cannot write '" + path.string() + "': " + OIIO::geterror());

    OIIO::ImageSpec spec(width, height, 3, type);
    spec.attribute("oiio:ColorSpace", format == ImageFileFormat::Png ? "sRGB" : "Linear");
    if (format == ImageFileFormat::Exr) {
        spec.attribute("compression", "zip");
        // OpenImageIO's EXR writer stamps the current time (capDate) unless DateTime is set; docs/design.md ("One frame")
        // says metadata holds no time, so it gets EXIF's "unknown date".
        spec.attribute("DateTime", "0000:00:00 00:00:00");
    }
    for (const auto& [key, value] : metadata) spec.attribute(key, value);

    TemporaryFile tmp(temporaryPathFor(path));
    if (!out->open(tmp.path().string(), spec))
        throw InputError("cannot write '" + path.string() + "': " + out->geterror());
    // RGBA in memory, RGB in the file: a 4-element x stride skips alpha.
    const auto pixelStride = static_cast<OIIO::stride_t>(4 * elementBytes);
    const bool ok = out->write_image(type, rgba, pixelStride);
    const bool closed = out->close();
    if (!ok || !closed) throw InputError("cannot write '" + path.string() + "': " + out->geterror());
    out.reset();
    tmp.commitTo(path);
}

} // namespace

ImageFileFormat imageFormatForPath(const std::filesystem::path& path, const std::string& field) {
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return ImageFileFormat::Png;
    if (ext == ".exr") return ImageFileFormat::Exr;
    throw FieldError(field, "'" + path.string() + "' must end in .png or .exr");
}

void checkOutputPathWritable(const std::filesystem::path& path, const std::string& field) {
    std::error_code ec;
    if (path.filename().empty() || std::filesystem::is_directory(path, ec))
        throw FieldError(field, "'" + path.string() + "' is a folder, not an image file name");
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    if (!std::filesystem::is_directory(folder, ec))
        throw FieldError(field, "folder '" + folder.string() + "' does not exist");
    if (::access(folder.c_str(), W_OK) != 0)
        throw FieldError(field, "folder '" + folder.string() + "' is not writable");
}

void writePng8(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba,
               const ImageMetadata& metadata) {
    writeImage(path, width, height, OIIO::TypeDesc::UINT8, rgba.data(), sizeof(std::uint8_t), rgba.size(),
               metadata);
}

void writePng16(const std::filesystem::path& path, int width, int height, std::span<const std::uint16_t> rgba,
                const ImageMetadata& metadata) {
    writeImage(path, width, height, OIIO::TypeDesc::UINT16, rgba.data(), sizeof(std::uint16_t), rgba.size(),
               metadata);
}

void writeExr(const std::filesystem::path& path, int width, int height, std::span<const float> rgba,
              const ImageMetadata& metadata) {
    writeImage(path, width, height, OIIO::TypeDesc::FLOAT, rgba.data(), sizeof(float), rgba.size(), metadata);
}

ImageMetadata readImageMetadata(const std::filesystem::path& path) {
    const std::string_view plugin = imagePluginForFile(path);
    if (plugin.empty()) throw InputError("cannot read '" + path.string() + "': unrecognised image format; " + kFileImageFormats);
    if (const std::string problem = imageFileLengthProblem(path); !problem.empty())
        throw InputError("cannot read '" + path.string() + "': " + problem);
    auto in = OIIO::ImageInput::create(plugin);
    OIIO::ImageSpec spec;
    if (!in || !in->open(path.string(), spec))
        throw InputError("cannot read '" + path.string() + "': " + (in ? in->geterror() : OIIO::geterror()));
    ImageMetadata result;
    for (const auto& param : in->spec().extra_attribs) {
        if (param.type() == OIIO::TypeDesc::STRING) result.emplace_back(param.name().string(), param.get_string());
    }
    in->close();
    return result;
}

} // namespace eyesim::io
