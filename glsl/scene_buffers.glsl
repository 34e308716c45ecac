// The scene's shader storage buffers, one per attribute (docs/design.md, "Untrusted data"), at the binding points of
// shared/scene_layout.h, and the scene's texture array. engine/render/gpu_scene_buffers.h uploads
// and binds them (GpuSceneBuffers::bind). Every array is runtime-sized: .length() is derived from
// the bound buffer's size, so indices checked against it can never read outside a buffer.
//
//   es_nodes[]       BvhNode     two-wide BVH, node 0 is the root
//   es_triVerts[]    TriVerts    world-space vertices, BVH leaf order
//   es_triNormals[]  TriNormals  unit vertex normals, same order
//   es_triUVs[]      TriUVs      texture coordinates, same order
//   es_triInfo[]     TriInfo     material / mesh / primitive of each triangle
//   es_materials[]   Material
//   es_lights[]      Light
//   es_globals       SceneGlobals (sky, ambient, counts)
//   es_sceneTextures sampler2DArray at texture unit ES_TEXTURE_UNIT_SCENE (sRGB, mipmapped)
//   es_load*(index)  the shading attributes through texel views (below)
#ifndef EYESIM_SCENE_BUFFERS_GLSL
#define EYESIM_SCENE_BUFFERS_GLSL

#include "shared/scene_layout.h"

layout(std430, binding = ES_BINDING_BVH_NODES) readonly restrict buffer EsBvhNodes {
    BvhNode es_nodes[];
};
layout(std430, binding = ES_BINDING_TRI_VERTS) readonly restrict buffer EsTriVerts {
    TriVerts es_triVerts[];
};
layout(std430, binding = ES_BINDING_TRI_NORMALS) readonly restrict buffer EsTriNormals {
    TriNormals es_triNormals[];
};
layout(std430, binding = ES_BINDING_TRI_UVS) readonly restrict buffer EsTriUVs {
    TriUVs es_triUVs[];
};
layout(std430, binding = ES_BINDING_TRI_INFO) readonly restrict buffer EsTriInfo {
    TriInfo es_triInfo[];
};
layout(std430, binding = ES_BINDING_MATERIALS) readonly restrict buffer EsMaterials {
    Material es_materials[];
};
layout(std430, binding = ES_BINDING_LIGHTS) readonly restrict buffer EsLights {
    Light es_lights[];
};
layout(std430, binding = ES_BINDING_SCENE_GLOBALS) readonly restrict buffer EsSceneGlobals {
    SceneGlobals es_globals;
};

layout(binding = ES_TEXTURE_UNIT_SCENE) uniform sampler2DArray es_sceneTextures;

// The same bytes through buffer-texture views (GpuSceneBuffers binds them at units 7–12), which
// the trace pass's shading reads: llvmpipe runs an SSBO load as one scalar load per lane and
// component (docs/performance.md), a texel fetch as one gather per 16 bytes. Float views for the
// all-float structs, RGBA32UI views (uintBitsToFloat, exact) for the mixed ones. Each count is the
// view's size over the struct's texels, so an index checked against it stays inside the buffer.
layout(binding = ES_TEXTURE_UNIT_TRI_NORMALS) uniform samplerBuffer es_triNormalTexels;
layout(binding = ES_TEXTURE_UNIT_TRI_UVS) uniform samplerBuffer es_triUVTexels;
layout(binding = ES_TEXTURE_UNIT_TRI_INFO) uniform usamplerBuffer es_triInfoTexels;
layout(binding = ES_TEXTURE_UNIT_MATERIALS) uniform usamplerBuffer es_materialTexels;
layout(binding = ES_TEXTURE_UNIT_LIGHTS) uniform usamplerBuffer es_lightTexels;
layout(binding = ES_TEXTURE_UNIT_SCENE_GLOBALS) uniform usamplerBuffer es_globalTexels;

uint es_materialCount() {
    return uint(textureSize(es_materialTexels)) / 5u;
}

uint es_lightCount() {
    return uint(textureSize(es_lightTexels)) / 5u;
}

TriNormals es_loadTriNormals(uint index) {
    int base = int(index) * 3;
    return TriNormals(texelFetch(es_triNormalTexels, base), texelFetch(es_triNormalTexels, base + 1),
                      texelFetch(es_triNormalTexels, base + 2));
}

TriUVs es_loadTriUVs(uint index) {
    int base = int(index) * 2;
    return TriUVs(texelFetch(es_triUVTexels, base), texelFetch(es_triUVTexels, base + 1));
}

TriInfo es_loadTriInfo(uint index) {
    uvec4 a = texelFetch(es_triInfoTexels, int(index));
    return TriInfo(a.x, a.y, a.z, a.w);
}

// The 5 texels of element `index` of a view whose elements are 80 bytes (Material, Light).
void es_fetch80(usamplerBuffer view, uint index, out uvec4 t[5]) {
    int base = int(index) * 5;
    for (int k = 0; k < 5; ++k) t[k] = texelFetch(view, base + k);
}

Material es_loadMaterial(uint index) {
    uvec4 t[5];
    es_fetch80(es_materialTexels, index, t);
    return Material(uintBitsToFloat(t[0].xyz), t[0].w, uintBitsToFloat(t[1].xyz), uintBitsToFloat(t[1].w),
                    uintBitsToFloat(t[2].xyz), uintBitsToFloat(t[2].w), uintBitsToFloat(t[3].xyz), t[3].w,
                    uintBitsToFloat(t[4]));
}

Light es_loadLight(uint index) {
    uvec4 t[5];
    es_fetch80(es_lightTexels, index, t);
    return Light(uintBitsToFloat(t[0].xyz), t[0].w, uintBitsToFloat(t[1].xyz), uintBitsToFloat(t[1].w),
                 uintBitsToFloat(t[2].xyz), uintBitsToFloat(t[2].w), uintBitsToFloat(t[3].xyz), t[3].w,
                 uintBitsToFloat(t[4].xyz), t[4].w);
}

SceneGlobals es_loadGlobals() {
    return SceneGlobals(uintBitsToFloat(texelFetch(es_globalTexels, 0)), uintBitsToFloat(texelFetch(es_globalTexels, 1)),
                        uintBitsToFloat(texelFetch(es_globalTexels, 2)), texelFetch(es_globalTexels, 3));
}

#endif
