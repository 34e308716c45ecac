// Reads PNG, JPEG, BMP, TIFF, OpenEXR, Radiance HDR and TGA images through OpenImageIO into the
// RGBA8 sRGB form (io/image.h) that scene textures use. The format is recognised from the file's
// magic number (TGA, which has none, from the extension ".tga") and only that format's decoder
// reads it: OpenImageIO on its own would hand an image its decoder cannot open to every plugin it
// has (FFmpeg, DICOM, OpenVDB, camera raw, ...). Block lengths are checked before the decoder
// reads them (io/image_length_check.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "io/image.h"

namespace eyesim::io {

// Decoded-size limits, checked from the file header before any pixel memory is allocated.
inline constexpr int kMaxImageDimensionPx = 16384;
inline constexpr std::size_t kMaxImageDecodedBytes = std::size_t{256} << 20; // RGBA8 bytes
// The largest texture the renderer keeps (the side of its texture array's layers,
// render::GpuSceneOptions::maxTextureSize): a larger image is downsampled while it is read.
inline constexpr int kMaxTextureSidePx = 4096;

// Reads the first subimage of `path`. Conversion to RGBA8 sRGB:
//  - 8- and 16-bit integer images are taken as sRGB-encoded and rescaled to 8 bits;
//  - floating-point images (EXR, HDR, float TIFF) are taken as linear unless the file says sRGB,
//    clamped to [0, 1] and sRGB-encoded (IEC 61966-2-1);
//  - 1 channel → grey, 2 → grey + alpha, 3 → RGB with opaque alpha, 4+ → the first four.
// An image larger than `maxSidePx` on a side is downsampled while it is read, a band of rows at a
// time (an area average in linear light), to fit maxSidePx × maxSidePx with its aspect ratio
// kept; Image8::fileWidth/fileHeight then give the file's size. Memory stays bounded by the
// result plus a few MiB, never the file's full-resolution RGBA. Decoder libraries' own stderr
// output is silenced (io/quiet_stderr.h); their reason is in the message.
// Image8::name is the path. Throws InputError "FILE: reason" (OIIO's reason where it gives
// one) for a missing, unreadable, unrecognised, undecodable, deep or oversized image.
[[nodiscard]] Image8 readImage(const std::filesystem::path& path, int maxSidePx = kMaxTextureSidePx);

// The same for an encoded image held in memory (e.g. a glTF image in a buffer view or data
// URI), read through io/memory_reader.h. `name` is used in messages and as Image8::name;
// the bytes' magic number picks the decoder (PNG, JPEG, BMP, TIFF or OpenEXR), or, for bytes
// without one, `mimeType` ("image/png", "image/jpeg"; empty: refused).
[[nodiscard]] Image8 readImageFromMemory(std::span<const std::uint8_t> bytes,
                                                 const std::string& name,
                                                 const std::string& mimeType = {},
                                                 int maxSidePx = kMaxTextureSidePx);

} // namespace eyesim::io
