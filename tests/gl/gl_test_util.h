// Shared fixture for GL tests: one EGL-surfaceless (llvmpipe) context per test program.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "gl/context.h"

namespace eyesim::test {

inline gl::Context& glContext() {
    static std::unique_ptr<gl::Context> context = gl::createHeadlessContext(gl::Backend::EglSurfaceless);
    context->makeCurrent();
    return *context;
}

} // namespace eyesim::test
