// A check of the lengths an image file declares for its blocks, run before the decoder reads it.
//
// Decoders trust the sizes a file declares: OpenEXR 3.1 and libpng 1.6 (Debian 12) allocate and
// read a header attribute's or chunk's declared size before they notice that the file is shorter.
// A 507-byte EXR whose first attribute claims 1.7 GB, or a 160-byte PNG whose tEXt chunk claims
// 1.8 GB, took 10–15 s and 1.8–1.9 GB of memory to be refused (both found by
// tests/fuzz/fuzz_image). This walks the block structure of those two formats, without
// interpreting any value, and reports a block whose declared length is negative, over the format's
// limit or past the end of the file:
//  - PNG: after the 8-byte signature, chunks of a 4-byte big-endian length (at most 2^31 − 1),
//    a 4-byte type, the data and a 4-byte CRC, until IEND;
//  - OpenEXR: the magic 76 2F 31 01 and a version word (bit 12: multi-part), then headers of
//    attributes (name, type name, each zero-terminated, then a 4-byte little-endian size and the
//    value), each header ended by a zero byte and a multi-part file's headers by one more.
// Other formats, and any other malformation, are left to the decoder, which reports them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace eyesim::io {

// The first block of the PNG or OpenEXR image in `bytes` whose declared length does not fit, as
// a reason for a message (e.g. "PNG chunk \"tEXt\" at byte 54 declares 1862271040 bytes, but
// the file has 94 bytes after its header"); empty when every block fits or the bytes are in
// another format.
[[nodiscard]] std::string imageLengthProblem(std::span<const std::uint8_t> bytes);

// The same for a file, reading only the blocks' headers; empty for a file that is neither PNG
// nor OpenEXR or cannot be read (the decoder then gives the reason).
[[nodiscard]] std::string imageFileLengthProblem(const std::filesystem::path& path);

} // namespace eyesim::io
