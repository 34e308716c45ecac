// Declares one std430 buffer of every shared struct so tests/gl/layout_test.cpp can read the
// driver's member offsets with glGetProgramResourceiv and compare them with C++ offsetof.
#include "shared/scene_layout.h"
#include "shared/eye_layout.h"
#include "shared/ray_layout.h"

layout(local_size_x = 1) in;

layout(std430, binding = 0) buffer ProbeNodes { BvhNode nodes[]; };
layout(std430, binding = 1) buffer ProbeTriVerts { TriVerts triVerts[]; };
layout(std430, binding = 2) buffer ProbeTriNormals { TriNormals triNormals[]; };
layout(std430, binding = 3) buffer ProbeTriUVs { TriUVs triUVs[]; };
layout(std430, binding = 4) buffer ProbeTriInfo { TriInfo triInfo[]; };
layout(std430, binding = 5) buffer ProbeMaterials { Material materials[]; };
layout(std430, binding = 6) buffer ProbeLights { Light lights[]; };
layout(std430, binding = 7) buffer ProbeGlobals { SceneGlobals globals[]; };
layout(std430, binding = 8) buffer ProbeEye { EyeBlock eyes[]; };
layout(std430, binding = 9) buffer ProbeRays { Ray rays[]; };
layout(std430, binding = 10) buffer ProbeHits { RayHit hits[]; };

void main() {
    // Touch every member so none is optimised away (the driver only reports active variables).
    nodes[0] = nodes[1];
    triVerts[0] = triVerts[1];
    triNormals[0] = triNormals[1];
    triUVs[0] = triUVs[1];
    triInfo[0] = triInfo[1];
    materials[0] = materials[1];
    lights[0] = lights[1];
    globals[0] = globals[1];
    eyes[0] = eyes[1];
    rays[0] = rays[1];
    hits[0] = hits[1];
}
