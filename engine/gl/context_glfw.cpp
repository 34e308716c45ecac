#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "gl/loader.h"
#include "gl/window.h"

namespace eyesim::gl {
namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description != nullptr ? description : "unknown GLFW error";
}

class GlfwContext final : public WindowContext {
public:
    explicit GlfwContext(GLFWwindow* window) : window_(window), id_(newContextId()) {}
    ~GlfwContext() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    void makeCurrent() override {
        glfwMakeContextCurrent(window_);
        if (!loadGlFunctions(reinterpret_cast<ProcAddressFn>(&glfwGetProcAddress), id_))
            throw BackendError("glfw: the context does not provide OpenGL 4.5 core functions");
    }
    GLFWwindow* window() const override { return window_; }
    void swapBuffers() override { glfwSwapBuffers(window_); }

private:
    GLFWwindow* window_;
    unsigned long long id_;
};

} // namespace

std::unique_ptr<WindowContext> createWindowContext(int width, int height, const std::string& title,
                                                   bool visible) {
    if (glfwInit() != GLFW_TRUE) throw BackendError("glfw: " + lastGlfwError());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
#ifndef NDEBUG
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
#endif
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window == nullptr) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        throw BackendError("glfw: no window with OpenGL 4.5 core (" + why + ")");
    }
    auto context = std::make_unique<GlfwContext>(window);
    context->makeCurrent();
    enableDebugOutput();
    return context;
}

} // namespace eyesim::gl
