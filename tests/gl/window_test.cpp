// The GLFW backend (the studio app's) opens a window with a GL 4.5 core context that draws and
// presents. Run under xvfb-run.
#include <array>

#include <gtest/gtest.h>
#include <glad/gl.h>

#include "gl/window.h"

namespace eyesim::gl {
namespace {

TEST(WindowContext, OpensCore45AndClearsTheDefaultFramebuffer) {
    auto window = createWindowContext(64, 48, "eyesim test", /*visible=*/false);
    EXPECT_EQ(window->backend(), Backend::Glfw);
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 45);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, 64, 48);
    glClearColor(1.0f, 0.0f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    std::array<unsigned char, 4> pixel{};
    glReadBuffer(GL_BACK);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    EXPECT_EQ(pixel[0], 255);
    EXPECT_EQ(pixel[1], 0);
    EXPECT_NEAR(pixel[2], 128, 1);
    window->swapBuffers();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

} // namespace
} // namespace eyesim::gl
