// Casts a buffer of rays against the scene's BVH and writes one hit record per ray
// (engine/bench/ray_caster.h). One invocation per ray. Each dispatch sees one chunk of the ray
// list: the caller points a buffer texture at that chunk's rays (2 RGBA32F texels a ray) and a
// buffer image at its hits (1 RGBA32UI texel a hit), so lists longer than one view may hold go in
// several dispatches. Texel fetches and image stores move whole vec4s, where llvmpipe runs an SSBO
// access as one scalar load or store per lane and component (1.03–1.05× the lens-ray rate,
// docs/performance.md attempt 30).
// ES_RAYCAST_LOCAL_SIZE (a define from the caller, default 64) sets the workgroup width.
// ES_RAYCAST_BUNDLES (a define) traces each subgroup's rays as one bundle (bvh_traverse.glsl's
// es_trace*Bundle); off by default, as it measured 2× slower on llvmpipe (docs/performance.md).
// ES_BVH_TWO_WIDE (a define) traverses the two-wide nodes instead of the four-wide ones.
#include "shared/ray_layout.h"
#include "bvh_traverse.glsl"

#ifndef ES_RAYCAST_LOCAL_SIZE
#define ES_RAYCAST_LOCAL_SIZE 64
#endif

layout(local_size_x = ES_RAYCAST_LOCAL_SIZE) in;

layout(binding = ES_TEXTURE_UNIT_RAYS) uniform samplerBuffer es_rayTexels;                           // Ray
layout(binding = ES_IMAGE_UNIT_HITS, rgba32ui) uniform writeonly restrict uimageBuffer es_hitTexels; // RayHit

layout(location = 0) uniform uint es_rayCount; // rays in this chunk
layout(location = 1) uniform uint es_mode;     // ES_RAYCAST_*

void es_storeHit(uint index, float t, uint triangle, float u, float v) {
    imageStore(es_hitTexels, int(index), uvec4(floatBitsToUint(t), triangle, floatBitsToUint(u), floatBitsToUint(v)));
}

void main() {
    uint index = gl_GlobalInvocationID.x;
    if (index >= es_rayCount || index >= uint(textureSize(es_rayTexels)) / 2u || index >= uint(imageSize(es_hitTexels)))
        return;
    vec4 a = texelFetch(es_rayTexels, int(index) * 2);
    vec4 b = texelFetch(es_rayTexels, int(index) * 2 + 1);
    Ray ray = Ray(a.xyz, a.w, b.xyz, b.w);
    if (es_mode == ES_RAYCAST_ANY) {
#ifndef ES_RAYCAST_BUNDLES
        bool occluded = es_traceAnyRange(ray.origin, ray.direction, ray.tMin, ray.tMax);
#else
        bool occluded = es_traceAnyBundle(ray.origin, ray.direction, ray.tMin, ray.tMax);
#endif
        es_storeHit(index, occluded ? 0.0f : ray.tMax, occluded ? 0u : ES_INVALID_INDEX, 0.0f, 0.0f);
    } else {
#ifndef ES_RAYCAST_BUNDLES
        EsHit hit = es_traceClosestRange(ray.origin, ray.direction, ray.tMin, ray.tMax);
#else
        EsHit hit = es_traceClosestBundle(ray.origin, ray.direction, ray.tMin, ray.tMax);
#endif
        es_storeHit(index, hit.t, hit.triangle, hit.u, hit.v);
    }
}
