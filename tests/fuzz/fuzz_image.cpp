// Image headers and data (io/image_read.h) through OpenImageIO: from memory, as glTF images are,
// and from a file named .tga, as scene textures are (so the magic number picks PNG, JPEG, BMP,
// TIFF, OpenEXR or Radiance HDR, and anything else goes to the TGA decoder). Small output sides
// keep each run fast and exercise the downsampling path.
#include "fuzz_util.h"
#include "io/image_read.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    eyesim::fuzz::expectOnlyInputErrors([&] { (void)eyesim::io::readImageFromMemory({data, size}, "fuzz", {}, 64); });
    const auto file = eyesim::fuzz::writeInput("image.tga", data, size);
    eyesim::fuzz::expectOnlyInputErrors([&] { (void)eyesim::io::readImage(file, 64); });
    return 0;
}
