// An in-memory image file for OpenImageIO's decoders that never reads outside its bytes.
//
// OpenImageIO 2.4's own IOMemReader::pread clamps a read's length by `size − offset` without
// checking that the offset is inside the buffer: a file whose tables point past its end (an
// OpenEXR chunk offset, found by tests/fuzz/fuzz_image) made it copy from beyond the buffer. Here
// a read at or past the end returns 0 bytes, as reading a file on disk there does, and the
// decoder reports a truncated file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <OpenImageIO/filesystem.h>

namespace eyesim::io {

class MemoryReader final : public OIIO::Filesystem::IOMemReader {
public:
    explicit MemoryReader(std::span<const std::uint8_t> bytes) : IOMemReader(bytes.data(), bytes.size()) {}
    std::size_t read(void* buf, std::size_t size) override;
    std::size_t pread(void* buf, std::size_t size, std::int64_t offset) override;
};

} // namespace eyesim::io
