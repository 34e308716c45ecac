#include "gl/objects.h"

#include <array>
#include <cstring>

namespace eyesim::gl {

Buffer makeBuffer(std::size_t bytes, const void* data, GLbitfield flags) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    // A zero-size buffer cannot be bound as an SSBO range; 16 bytes keeps every binding valid.
    constexpr std::size_t kMinBytes = 16;
    if (bytes >= kMinBytes) {
        glNamedBufferStorage(id, static_cast<GLsizeiptr>(bytes), data, flags);
    } else {
        std::array<unsigned char, kMinBytes> padded{};
        if (data != nullptr) std::memcpy(padded.data(), data, bytes);
        glNamedBufferStorage(id, static_cast<GLsizeiptr>(kMinBytes), padded.data(), flags);
    }
    return Buffer(id);
}

Texture makeTexture(GLenum target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return Texture(id);
}

Framebuffer makeFramebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return Framebuffer(id);
}

VertexArray makeVertexArray() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return VertexArray(id);
}

} // namespace eyesim::gl
