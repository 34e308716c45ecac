#include "gl/loader.h"

#include <cstdio>

#include <glad/gl.h>

namespace eyesim::gl {
namespace {
unsigned long long gLoadedFor = 0;
unsigned long long gNextId = 1;
ProcAddressFn gGetProc = nullptr;

GLADapiproc loadThrough(const char* name) { return reinterpret_cast<GLADapiproc>(gGetProc(name)); }

#ifndef NDEBUG
void GLAPIENTRY debugCallback(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                              GLsizei /*length*/, const GLchar* message, const void* /*user*/) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    std::fprintf(stderr, "GL debug [%s, id %u]: %s\n",
                 type == GL_DEBUG_TYPE_ERROR ? "error" : "warning", id, message);
}
#endif
} // namespace

unsigned long long newContextId() { return gNextId++; }

bool loadGlFunctions(ProcAddressFn getProcAddress, unsigned long long contextId) {
    if (contextId != 0 && contextId == gLoadedFor) return true;
    gGetProc = getProcAddress;
    const int version = gladLoadGL(&loadThrough);
    gLoadedFor = 0;
    if (version == 0) return false;
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) return false;
    gLoadedFor = contextId;
    return true;
}

void enableDebugOutput() {
#ifndef NDEBUG
    if (GLAD_GL_KHR_debug || glDebugMessageCallback != nullptr) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(&debugCallback, nullptr);
    }
#endif
}

} // namespace eyesim::gl
