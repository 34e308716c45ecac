// Reads every shading attribute of the bound scene through its texel view (scene_buffers.glsl's
// es_load*, what the trace pass shades with) and writes it back as its std430 struct, so
// tests/render/texel_views_test.cpp can compare the bytes with the ones uploaded. One invocation
// per element; counts[] gets the element counts the views report.
#include "scene_buffers.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = 14) writeonly buffer OutNormals { TriNormals outNormals[]; };
layout(std430, binding = 15) writeonly buffer OutUVs { TriUVs outUVs[]; };
layout(std430, binding = 16) writeonly buffer OutInfo { TriInfo outInfo[]; };
layout(std430, binding = 17) writeonly buffer OutMaterials { Material outMaterials[]; };
layout(std430, binding = 18) writeonly buffer OutLights { Light outLights[]; };
layout(std430, binding = 19) writeonly buffer OutGlobals { SceneGlobals outGlobals; uvec4 counts; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint triangles = uint(textureSize(es_triNormalTexels)) / 3u;
    if (i < triangles && i < uint(outNormals.length())) outNormals[i] = es_loadTriNormals(i);
    if (i < uint(textureSize(es_triUVTexels)) / 2u && i < uint(outUVs.length())) outUVs[i] = es_loadTriUVs(i);
    if (i < uint(textureSize(es_triInfoTexels)) && i < uint(outInfo.length())) outInfo[i] = es_loadTriInfo(i);
    if (i < es_materialCount() && i < uint(outMaterials.length())) outMaterials[i] = es_loadMaterial(i);
    if (i < es_lightCount() && i < uint(outLights.length())) outLights[i] = es_loadLight(i);
    if (i == 0u) {
        outGlobals = es_loadGlobals();
        counts = uvec4(triangles, es_materialCount(), es_lightCount(), 0u);
    }
}
