// EGL backends: a device display (headless GPU servers) and Mesa's surfaceless platform
// (llvmpipe). Both create a GL 4.5 core context with no config and no surface
// (EGL_KHR_no_config_context + EGL_KHR_surfaceless_context); rendering goes to FBOs.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "gl/backends.h"
#include "gl/loader.h"

namespace eyesim::gl {
namespace {

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[n] == ' ' || p[n] == '\0';
        if (startOk && endOk) return true;
    }
    return false;
}

template <typename Fn>
Fn eglProc(const char* name) {
    return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

ProcAddressFn eglLoader() { return reinterpret_cast<ProcAddressFn>(&eglGetProcAddress); }

std::string eglErrorString(EGLint error) {
    switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(error);
    }
}

class EglContext final : public Context {
public:
    EglContext(Backend backend, EGLDisplay display, EGLContext context)
        : backend_(backend), display_(display), context_(context), id_(newContextId()) {}
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        // The display is not terminated: EGL displays are per-platform singletons shared by every
        // context on them, and terminating one would invalidate the others.
    }
    Backend backend() const override { return backend_; }
    void makeCurrent() override {
        if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE)
            throw BackendError("eglMakeCurrent failed: " + eglErrorString(eglGetError()));
        if (!loadGlFunctions(eglLoader(), id_))
            throw BackendError("the context does not provide OpenGL 4.5 core functions");
    }

private:
    Backend backend_;
    EGLDisplay display_;
    EGLContext context_;
    unsigned long long id_;
};

// Initialises `display` and creates a current GL 4.5 core context on it.
std::unique_ptr<Context> contextOnDisplay(Backend backend, EGLDisplay display, const std::string& what) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || eglInitialize(display, &major, &minor) != EGL_TRUE)
        throw BackendError(what + ": eglInitialize failed (" + eglErrorString(eglGetError()) + ")");
    const char* exts = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(exts, "EGL_KHR_no_config_context") || !hasExtension(exts, "EGL_KHR_surfaceless_context")) {
        eglTerminate(display);
        throw BackendError(what + ": needs EGL_KHR_no_config_context and EGL_KHR_surfaceless_context");
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
        eglTerminate(display);
        throw BackendError(what + ": eglBindAPI(EGL_OPENGL_API) failed");
    }
    std::vector<EGLint> attribs = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
#ifndef NDEBUG
    attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
#endif
    attribs.push_back(EGL_NONE);
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs.data());
    if (context == EGL_NO_CONTEXT) {
        const std::string err = eglErrorString(eglGetError());
        eglTerminate(display);
        throw BackendError(what + ": no OpenGL 4.5 core context (" + err + ")");
    }
    auto result = std::make_unique<EglContext>(backend, display, context);
    result->makeCurrent();
    enableDebugOutput();
    return result;
}

} // namespace

std::unique_ptr<Context> createEglSurfacelessContext() {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExts, "EGL_MESA_platform_surfaceless"))
        throw BackendError("egl-surfaceless: EGL_MESA_platform_surfaceless is not available");
    auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (getPlatformDisplay == nullptr) throw BackendError("egl-surfaceless: no eglGetPlatformDisplayEXT");
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    return contextOnDisplay(Backend::EglSurfaceless, display, "egl-surfaceless");
}

std::unique_ptr<Context> createEglDeviceContext(bool allowSoftware) {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExts, "EGL_EXT_device_enumeration") && !hasExtension(clientExts, "EGL_EXT_device_base"))
        throw BackendError("egl-device: EGL_EXT_device_enumeration is not available");
    auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto queryDeviceString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (queryDevices == nullptr || queryDeviceString == nullptr || getPlatformDisplay == nullptr)
        throw BackendError("egl-device: device enumeration entry points are missing");
    EGLint count = 0;
    if (queryDevices(0, nullptr, &count) != EGL_TRUE || count <= 0)
        throw BackendError("egl-device: no EGL devices");
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    queryDevices(count, devices.data(), &count);

    // Hardware devices first; Mesa's software device (llvmpipe) only when allowed, last.
    std::vector<EGLDeviceEXT> ordered, software;
    for (EGLDeviceEXT d : devices) {
        const char* exts = queryDeviceString(d, EGL_EXTENSIONS);
        (hasExtension(exts, "EGL_MESA_device_software") ? software : ordered).push_back(d);
    }
    if (allowSoftware) ordered.insert(ordered.end(), software.begin(), software.end());
    std::string failures;
    for (EGLDeviceEXT d : ordered) {
        try {
            EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, d, nullptr);
            return contextOnDisplay(Backend::EglDevice, display, "egl-device");
        } catch (const BackendError& e) {
            failures += std::string(failures.empty() ? "" : "; ") + e.what();
        }
    }
    if (ordered.empty())
        throw BackendError("egl-device: no hardware EGL device (" + std::to_string(software.size()) +
                           " software device(s) skipped)");
    throw BackendError(failures);
}

} // namespace eyesim::gl
