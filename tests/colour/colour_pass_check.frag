#version 450
// Compile check: glsl/shared/colour.h must be valid GLSL 4.50 (run by CTest with glslangValidator).
#extension GL_GOOGLE_include_directive : require
#include "shared/colour.h"

layout(std140, binding = ES_BINDING_COLOUR) uniform ColourUniforms { ColourBlock u_colour; };
layout(location = 0) in vec3 v_radiance;
layout(location = 0) out vec4 o_colour;

void main() {
    vec3 c = es_colourPass(u_colour, v_radiance);
    o_colour = vec4(c + es_srgbDecode(c) * 0.0, 1.0);
}
