// OSMesa backend: Mesa's off-screen API (removed in Mesa 25.1; optional at build time). It renders
// into a client buffer; eyesim draws into FBOs, so a 1×1 buffer is enough.
#include "core/error.h"
#include "gl/backends.h"
#include "gl/loader.h"

#ifdef EYESIM_HAVE_OSMESA
#include <GL/osmesa.h>

#include <array>

namespace eyesim::gl {
namespace {
class OSMesaContextImpl final : public Context {
public:
    explicit OSMesaContextImpl(OSMesaContext context) : context_(context), id_(newContextId()) {}
    ~OSMesaContextImpl() override { OSMesaDestroyContext(context_); }
    Backend backend() const override { return Backend::OSMesa; }
    void makeCurrent() override {
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw BackendError("osmesa: OSMesaMakeCurrent failed");
        if (!loadGlFunctions(reinterpret_cast<ProcAddressFn>(&OSMesaGetProcAddress), id_))
            throw BackendError("osmesa: the context does not provide OpenGL 4.5 core functions");
    }

private:
    OSMesaContext context_;
    std::array<unsigned char, 4> buffer_{};
    unsigned long long id_;
};
} // namespace

std::unique_ptr<Context> createOSMesaContext() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context == nullptr) throw BackendError("osmesa: no OpenGL 4.5 core context");
    auto result = std::make_unique<OSMesaContextImpl>(context);
    result->makeCurrent();
    enableDebugOutput();
    return result;
}
} // namespace eyesim::gl

#else

namespace eyesim::gl {
std::unique_ptr<Context> createOSMesaContext() {
    throw BackendError("osmesa: this build has no OSMesa backend (configured with EYESIM_WITH_OSMESA=OFF)");
}
} // namespace eyesim::gl

#endif
