// The GLFW window backend (the studio app): a GL 4.5 core context with a window and swap chain.
#pragma once

#include <memory>
#include <string>

#include "gl/context.h"

struct GLFWwindow;

namespace eyesim::gl {

class WindowContext : public Context {
public:
    Backend backend() const override { return Backend::Glfw; }
    virtual GLFWwindow* window() const = 0;
    virtual void swapBuffers() = 0;
};

// Opens a window (hidden when `visible` is false) with a current GL 4.5 core context.
// Throws BackendError when there is no display or no GL 4.5 core.
std::unique_ptr<WindowContext> createWindowContext(int width, int height, const std::string& title,
                                                   bool visible = true);

} // namespace eyesim::gl
