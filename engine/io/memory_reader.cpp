#include "io/memory_reader.h"

#include <algorithm>
#include <cstring>

namespace eyesim::io {

std::size_t MemoryReader::read(void* buf, std::size_t size) {
    const std::size_t n = pread(buf, size, m_pos);
    m_pos += static_cast<std::int64_t>(n);
    return n;
}

std::size_t MemoryReader::pread(void* buf, std::size_t size, std::int64_t offset) {
    const auto length = static_cast<std::uint64_t>(m_buf.size()); // OIIO's span size is signed
    if (buf == nullptr || offset < 0 || static_cast<std::uint64_t>(offset) >= length) return 0;
    const auto at = static_cast<std::size_t>(offset);
    const std::size_t n = std::min<std::size_t>(size, static_cast<std::size_t>(length) - at);
    std::memcpy(buf, m_buf.data() + at, n);
    return n;
}

} // namespace eyesim::io
