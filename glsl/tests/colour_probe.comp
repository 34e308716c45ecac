// Runs shared/colour.h's functions on the GPU for tests/colour/colour_gl_test.cpp, which compares
// them with the same header compiled as C++ and with the double-precision CPU transform.
#include "shared/colour.h"

layout(local_size_x = 64) in;

layout(std140, binding = ES_BINDING_COLOUR) uniform ColourUniforms { ColourBlock u_colour; };
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer CvdOut { vec4 cvdOut[]; };
layout(std430, binding = 2) writeonly buffer PassOut { vec4 passOut[]; };
layout(std430, binding = 3) writeonly buffer EncodeOut { vec4 encodeOut[]; };
layout(std430, binding = 4) writeonly buffer DecodeOut { vec4 decodeOut[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(inputs.length())) {
        return;
    }
    vec3 c = inputs[i].xyz;
    cvdOut[i] = vec4(es_applyCvd(u_colour, c), 0.0f);
    passOut[i] = vec4(es_colourPass(u_colour, c), 0.0f);
    vec3 unit = clamp(c, 0.0f, 1.0f);
    encodeOut[i] = vec4(es_srgbEncode(unit), 0.0f);
    decodeOut[i] = vec4(es_srgbDecode(unit), 0.0f);
}
