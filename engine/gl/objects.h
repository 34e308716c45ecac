// Move-only RAII owners for GL objects. Each holds one GL name and deletes it on destruction;
// none is copyable. Use them only while a context is current.
#pragma once

#include <cstddef>
#include <utility>

#include <glad/gl.h>

namespace eyesim::gl {

template <typename Deleter>
class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    [[nodiscard]] GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_ != 0) Deleter{}(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

struct BufferDeleter { void operator()(GLuint id) const { glDeleteBuffers(1, &id); } };
struct TextureDeleter { void operator()(GLuint id) const { glDeleteTextures(1, &id); } };
struct FramebufferDeleter { void operator()(GLuint id) const { glDeleteFramebuffers(1, &id); } };
struct RenderbufferDeleter { void operator()(GLuint id) const { glDeleteRenderbuffers(1, &id); } };
struct VertexArrayDeleter { void operator()(GLuint id) const { glDeleteVertexArrays(1, &id); } };
struct ProgramDeleter { void operator()(GLuint id) const { glDeleteProgram(id); } };
struct ShaderDeleter { void operator()(GLuint id) const { glDeleteShader(id); } };
struct QueryDeleter { void operator()(GLuint id) const { glDeleteQueries(1, &id); } };

using Buffer = Handle<BufferDeleter>;
using Texture = Handle<TextureDeleter>;
using Framebuffer = Handle<FramebufferDeleter>;
using Renderbuffer = Handle<RenderbufferDeleter>;
using VertexArray = Handle<VertexArrayDeleter>;
using Program = Handle<ProgramDeleter>;
using Shader = Handle<ShaderDeleter>;
using Query = Handle<QueryDeleter>;

// Creates an immutable buffer (glNamedBufferStorage) of `bytes` bytes, initialised from `data`
// (may be null). A zero-size request allocates 16 bytes so bindings stay valid.
Buffer makeBuffer(std::size_t bytes, const void* data, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
// Creates a texture of `target` (glCreateTextures).
Texture makeTexture(GLenum target);
Framebuffer makeFramebuffer();
VertexArray makeVertexArray();

} // namespace eyesim::gl
