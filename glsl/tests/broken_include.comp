// Test input for the #include resolver: the error is in the included file, line 5 there.
layout(local_size_x = 1) in;
#include "broken.glsl"
void main() {}
