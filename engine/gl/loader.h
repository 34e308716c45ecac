// Loads the glad GL 4.5 core function pointers from a backend's proc-address function. Kept apart
// from <glad/gl.h> so backends whose headers clash with glad's (OSMesa's <GL/osmesa.h> pulls in
// <GL/gl.h>) can still load the functions.
#pragma once

namespace eyesim::gl {

using ProcAddressFn = void (*(*)(const char* name))();

// Loads every GL function through `getProcAddress` for the context current now; `contextId`
// identifies the context, so switching between contexts of different drivers reloads the table.
// Returns false when the context is not at least GL 4.5 core.
bool loadGlFunctions(ProcAddressFn getProcAddress, unsigned long long contextId);

// A process-unique id for a new context (ids are never reused, unlike addresses).
unsigned long long newContextId();

// Installs a KHR_debug callback that prints driver errors/warnings to stderr (debug builds).
void enableDebugOutput();

} // namespace eyesim::gl
