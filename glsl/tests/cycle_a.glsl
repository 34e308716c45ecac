// Test input: includes cycle_b.glsl, which includes this file again.
#include "cycle_b.glsl"
