// Test input: closes the include cycle started by cycle_a.glsl.
#include "cycle_a.glsl"
