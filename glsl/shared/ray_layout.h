// Ray and hit buffers of glsl/raycast.comp (engine/bench/ray_caster.h): a list of rays in, one hit
// record per ray out. Used by the GPU-vs-Embree tests and `eyesim bench`.
#ifndef EYESIM_SHARED_RAY_LAYOUT_H
#define EYESIM_SHARED_RAY_LAYOUT_H

#include "common.h"
#include "scene_layout.h"

// A dispatch's rays as a buffer texture (RGBA32F, 2 texels a ray) after the scene's texture
// units (scene_layout.h 0–12), and its hits as a buffer image (RGBA32UI, 1 texel a hit).
#define ES_TEXTURE_UNIT_RAYS 13
#define ES_IMAGE_UNIT_HITS 0
#if ES_TEXTURE_UNIT_RAYS <= ES_TEXTURE_UNIT_SCENE_GLOBALS
#error "the ray caster's texture unit overlaps the scene's (0-12)"
#endif

// raycast.comp modes (uniform es_mode).
#define ES_RAYCAST_CLOSEST 0u  // closest hit: t, triangle, u, v
#define ES_RAYCAST_ANY 1u      // any hit (shadow ray): triangle = 0 when occluded, ES_INVALID_INDEX when not

ES_BEGIN_NAMESPACE

// A ray segment: hits count when tMin < t < tMax; t is in units of |direction|.
struct Ray {
    vec3 origin;    float tMin; // 16 bytes
    vec3 direction; float tMax; // 32 bytes
};

// The closest hit of one ray: triangle is a leaf-order index (ES_INVALID_INDEX = miss, then t = tMax);
// the hit point is (1 − u − v)·v0 + u·v1 + v·v2.
struct RayHit {
    float t;       // 4 bytes
    uint triangle; // 8 bytes
    float u;       // 12 bytes
    float v;       // 16 bytes
};

ES_END_NAMESPACE

#ifdef __cplusplus
static_assert(sizeof(eyesim::gpu::Ray) == 32);
static_assert(sizeof(eyesim::gpu::RayHit) == 16);
#endif

#endif
