// The concrete context backends behind gl::Context (internal to engine/gl). Each factory returns
// a current context with GL loaded, or throws BackendError saying why it could not.
#pragma once

#include <memory>

#include "gl/context.h"

namespace eyesim::gl {

// EGL on a device from EGL_EXT_device_enumeration. `allowSoftware`: accept Mesa's software device
// (EGL_MESA_device_software) when no hardware device works.
std::unique_ptr<Context> createEglDeviceContext(bool allowSoftware);
// EGL on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): llvmpipe on CPU-only machines.
std::unique_ptr<Context> createEglSurfacelessContext();
// OSMesa (Mesa < 25.1); throws BackendError when built without it.
std::unique_ptr<Context> createOSMesaContext();

} // namespace eyesim::gl
