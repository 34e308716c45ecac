// The GPU scene layout: one std430 buffer per attribute, declared once for C++ and GLSL.
// Triangles are stored in BVH leaf order (triangle i of every buffer is the same triangle).
// C++ checks sizes here with static_assert; tests/gl checks offsets with glGetProgramResourceiv.
#ifndef EYESIM_SHARED_SCENE_LAYOUT_H
#define EYESIM_SHARED_SCENE_LAYOUT_H

#include "common.h"

// Shader storage binding points (one buffer per attribute, docs/design.md, "Untrusted data").
#define ES_BINDING_BVH_NODES 0
#define ES_BINDING_TRI_VERTS 1
#define ES_BINDING_TRI_NORMALS 2
#define ES_BINDING_TRI_UVS 3
#define ES_BINDING_TRI_INFO 4
#define ES_BINDING_MATERIALS 5
#define ES_BINDING_LIGHTS 6
#define ES_BINDING_SCENE_GLOBALS 7

// Texture unit of the scene's texture array (sampler2DArray, sRGB texels).
#define ES_TEXTURE_UNIT_SCENE 0
// Texture units at which the BVH node and triangle vertex buffers are also bound as RGBA32F
// buffer textures (samplerBuffer; the same buffer objects, 4 and 3 texels per element): the
// traversal's fetch path (glsl/bvh_traverse.glsl).
#define ES_TEXTURE_UNIT_BVH_NODES 4
#define ES_TEXTURE_UNIT_TRI_VERTS 5
// Texture unit of the quantised four-wide nodes (BvhQuantNode, 4 RGBA32UI texels each): the
// closest-hit traversal's node fetch (glsl/bvh_traverse.glsl). Its buffer is only a texture, no SSBO.
#define ES_TEXTURE_UNIT_BVH_WIDE_NODES 6
// Texel views of the shading attributes (scene_buffers.glsl's es_load*): 7–12.
#define ES_TEXTURE_UNIT_TRI_NORMALS 7
#define ES_TEXTURE_UNIT_TRI_UVS 8
#define ES_TEXTURE_UNIT_TRI_INFO 9
#define ES_TEXTURE_UNIT_MATERIALS 10
#define ES_TEXTURE_UNIT_LIGHTS 11
#define ES_TEXTURE_UNIT_SCENE_GLOBALS 12

// Traversal bounds: a fixed stack and an iteration cap, so bad data gives a miss, never a hang.
#define ES_BVH_STACK_SIZE 64
#define ES_BVH_MAX_ITERATIONS 1000000u

// A BvhNode child index with count == 0 is an interior node; count > 0 is a leaf holding
// triangles [index, index + count). An absent child has count == 0, index == ES_INVALID_INDEX
// and an inverted (empty) box, so it is never entered.
#define ES_INVALID_INDEX 0xFFFFFFFFu
#define ES_NO_TEXTURE 0xFFFFFFFFu

// Material flags.
#define ES_MATERIAL_UNLIT 1u       // emits `emission` as its colour (picture planes, screens); no shading
#define ES_MATERIAL_MIRROR 2u      // perfect specular reflection tinted by `reflectance`
#define ES_MATERIAL_DIELECTRIC 4u  // Fresnel reflection + refraction with `ior`
#define ES_MATERIAL_TWO_SIDED 8u   // shade back faces with the flipped normal

// Light types.
#define ES_LIGHT_POINT 0u
#define ES_LIGHT_DIRECTIONAL 1u
#define ES_LIGHT_SPOT 2u
#define ES_LIGHT_RECT 3u

ES_BEGIN_NAMESPACE

// Two-wide BVH node (Aila & Laine 2009): both children's boxes in one 64-byte fetch.
struct BvhNode {
    vec3 leftMin;  uint left;        // 16 bytes: node index, or first triangle when leftCount > 0
    vec3 leftMax;  uint leftCount;   // 32 bytes: 0 = interior node
    vec3 rightMin; uint right;       // 48 bytes
    vec3 rightMax; uint rightCount;  // 64 bytes
};

// A four-wide BVH node (bvh/four_wide.h collapses the two-wide BVH into these), its children's
// boxes quantised to one byte per plane: 64 bytes, 4 texels, where float boxes would take 128.
// Child c's box on axis a is [origin[a] + lo[a]_c · s[a], origin[a] + hi[a]_c · s[a]], where x_c
// is byte c (bits 8c…8c + 7) of x and s[a] = 2^(e[a] − 127), e[a] byte a of `exponents`; every
// product q · s is exact in float, so the CPU and the GPU decode the same box, and it contains
// the child's full-precision box. Byte c of lo.w is child c's triangle count: 0 is an interior
// child, index[c] its wide node (always after this one); > 0 a leaf holding triangles
// [index[c], index[c] + count). An absent child has count 0, index ES_INVALID_INDEX and box bytes
// lo 255, hi 0 (inverted; traversal skips it by its index). Node 0 is the root.
#define ES_BVH_WIDTH 4
struct BvhQuantNode {
    vec3 origin; uint exponents; // 16 bytes
    uvec4 lo;                    // 32 bytes: xyz the minima, w the counts
    uvec4 hi;                    // 48 bytes: xyz the maxima, w 0
    uvec4 index;                 // 64 bytes
};

// World-space vertices (w = 1).
struct TriVerts {
    vec4 v0; // 16 bytes
    vec4 v1; // 32 bytes
    vec4 v2; // 48 bytes
};

// World-space unit vertex normals (w = 0).
struct TriNormals {
    vec4 n0; // 16 bytes
    vec4 n1; // 32 bytes
    vec4 n2; // 48 bytes
};

// Texture coordinates: uv01 = (u0, v0, u1, v1), uv2 = (u2, v2, 0, 0).
struct TriUVs {
    vec4 uv01; // 16 bytes
    vec4 uv2;  // 32 bytes
};

// Per-triangle indices back into the scene: material, source mesh and its triangle number.
struct TriInfo {
    uint material;  // 4 bytes: index into the material buffer
    uint mesh;      // 8 bytes: scene mesh index
    uint primitive; // 12 bytes: triangle index within that mesh
    uint flags;     // 16 bytes: reserved, 0
};

// Whitted material. Colours are linear RGB.
struct Material {
    vec3 diffuse;      uint textureLayer; // 16 bytes: albedo (multiplies the texture); layer or ES_NO_TEXTURE
    vec3 specular;     float shininess;   // 32 bytes: Blinn-Phong specular colour and exponent
    vec3 emission;     float ior;         // 48 bytes: emitted radiance (the colour of UNLIT surfaces); dielectric IOR
    vec3 reflectance;  uint flags;        // 64 bytes: mirror tint; ES_MATERIAL_* flags
    vec4 uvTransform;                     // 80 bytes: texel uv = fract(uv) * xy + zw inside the layer
};

// Lights. Directions are unit vectors in the direction the light travels.
struct Light {
    vec3 position;  uint type;      // 16 bytes: point/spot position; rect light corner; ES_LIGHT_*
    vec3 direction; float cosOuter; // 32 bytes: directional/spot/rect direction; spot outer cone cosine
    vec3 intensity; float cosInner; // 48 bytes: point/spot: radiant intensity (W/sr, per RGB); directional: irradiance; rect: radiance
    vec3 edgeU;     uint samples;   // 64 bytes: rect light edge vectors (corner + a*edgeU + b*edgeV); shadow samples per rect light
    vec3 edgeV;     uint pad0;      // 80 bytes
};

struct SceneGlobals {
    vec4 skyTop;     // 16 bytes: background radiance looking straight up (rgb)
    vec4 skyBottom;  // 32 bytes: background radiance looking straight down (rgb)
    vec4 ambient;    // 48 bytes: ambient radiance added to diffuse surfaces (rgb)
    uvec4 counts;    // 64 bytes: nodes, triangles, materials, lights
};

ES_END_NAMESPACE

#ifdef __cplusplus
static_assert(sizeof(eyesim::gpu::BvhNode) == 64);
static_assert(sizeof(eyesim::gpu::BvhQuantNode) == 64);
static_assert(sizeof(eyesim::gpu::TriVerts) == 48);
static_assert(sizeof(eyesim::gpu::TriNormals) == 48);
static_assert(sizeof(eyesim::gpu::TriUVs) == 32);
static_assert(sizeof(eyesim::gpu::TriInfo) == 16);
static_assert(sizeof(eyesim::gpu::Material) == 80);
static_assert(sizeof(eyesim::gpu::Light) == 80);
static_assert(sizeof(eyesim::gpu::SceneGlobals) == 64);
#endif

#endif
