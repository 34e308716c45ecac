// Trace pass (docs/design.md, "One frame"): for every pixel of a run of work groups and a range
// of pupil samples, the rays of the eye model (shared/eye_rays.h: es_eyeSample and
// es_eyeRayForSample, t_s = t − F·s − ∇W(s), then the spectacle lens), taken to world space by the
// eye's pose, Whitted-shaded (shading.glsl), and added to the RGBA32F accumulation image as
// (Σ w·T·L, Σ w), w = the Stiles–Crawford weight and T the IOL design's radiance weight of the
// sample's focal channel (1 without a design; below 1 overall where light is lost to higher orders,
// so the image is dimmer). Each LCA band traces its own ray with its own focus and adds its radiance
// times the band's RGB weight.
//
// The centre ray of the paper's pattern (s = 0, sample 0) is the chief ray when no spectacle lens
// (nor a spectacle design) is worn and ∇W(0) = 0; its primary hit is then the G-buffer's triangle.
// Every other ray's primary hit comes from BVH traversal.
//
// Pinhole mode (ES_TRACE_PINHOLE) traces only the chief ray through O per pixel: the sharp
// reference view (no defocus), used for side-by-side comparison and the automatic pupil.
//
// Work: a dispatch of N×1×1 groups covers groups [first, first + N) of the image's row-major list
// of ES_TRACE_GROUP_SIZE² tiles, so the renderer can cut a frame into slices of any size; each
// pixel's result depends only on its own samples, never on how the frame was cut.
#include "shading.glsl"
#include "shared/pass_layout.h"

layout(local_size_x = ES_TRACE_GROUP_SIZE, local_size_y = ES_TRACE_GROUP_SIZE, local_size_z = 1) in;

layout(std430, binding = ES_BINDING_EYE) readonly restrict buffer EsEye {
    EyeBlock es_eye;
};

layout(binding = ES_IMAGE_UNIT_ACCUMULATION, rgba32f) uniform restrict image2D uAccumulation;  // (Σ w·L, Σ w)
layout(binding = ES_IMAGE_UNIT_GBUFFER_IDS, rg32ui) uniform readonly restrict uimage2D uGBufferIds; // (triangle + 1, material)

layout(location = ES_TRACE_LOC_GROUP_FIRST) uniform uint uGroupFirst;
layout(location = ES_TRACE_LOC_IMAGE_SIZE) uniform ivec2 uImageSize;
layout(location = ES_TRACE_LOC_SAMPLE_RANGE) uniform uvec2 uSampleRange;
layout(location = ES_TRACE_LOC_MAX_DEPTH) uniform uint uMaxDepth;
layout(location = ES_TRACE_LOC_MODE) uniform uint uMode;
layout(location = ES_TRACE_LOC_EYE_TO_WORLD) uniform mat4 uEyeToWorld;
layout(location = ES_TRACE_LOC_COUNT_RAYS) uniform uint uCountRays;

layout(std430, binding = ES_BINDING_RAY_COUNTER) restrict buffer EsRayCounter {
    uint es_rayCounter;
};

// The primary hit of the chief ray from the G-buffer: the rasterised triangle, intersected exactly
// (so t, u, v are the traversal's). `found` is false when the rasteriser saw nothing (sky), or
// when the exact test misses by rounding on an edge: the caller then traverses.
EsHit es_gbufferHit(ivec2 pixel, vec3 origin, vec3 dir, out bool valid) {
    uint id = imageLoad(uGBufferIds, pixel).x;
    valid = true;
    if (id == 0u) return EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    uint triangle = id - 1u;
    if (triangle >= uint(es_triVerts.length())) {
        valid = false;
        return EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    }
    TriVerts v = es_triVerts[triangle];
    vec3 tuv = es_intersectTriangle(es_makeRay(origin, dir), v.v0.xyz, v.v1.xyz, v.v2.xyz);
    valid = tuv.x > 0.0f && tuv.x < 3.0e38f;
    return EsHit(tuv.x, triangle, tuv.y, tuv.z, valid);
}

// Radiance along an eye-space ray.
vec3 es_traceEyeRay(EyeRay ray, ivec2 pixel, bool fromGBuffer, float coneSpread, uint key) {
    vec3 origin = (uEyeToWorld * vec4(ray.origin, 1.0f)).xyz;
    vec3 dir = normalize(mat3(uEyeToWorld) * ray.direction);
    bool havePrimary = false;
    EsHit primary = EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    if (fromGBuffer) primary = es_gbufferHit(pixel, origin, dir, havePrimary);
    return es_whittedRadiance(origin, dir, havePrimary, primary, uMaxDepth, coneSpread, key);
}

void main() {
    uint groupsX = (uint(uImageSize.x) + uint(ES_TRACE_GROUP_SIZE) - 1u) / uint(ES_TRACE_GROUP_SIZE);
    uint group = uGroupFirst + gl_WorkGroupID.x;
    // Invocation i of the tile's 64 takes pixel (x, y) with x = i bits 0, 1, 3 and y = i bits 2, 4,
    // 5: each run of 8 invocations — the lanes of one SIMD vector on llvmpipe — is a 4 × 2 block
    // rather than a row of 8, so its rays stay closer together (1.04–1.05× the frame,
    // docs/performance.md attempt 22). Which pixel an invocation takes changes no pixel's value.
#if ES_TRACE_GROUP_SIZE != 8
#error "the 4 x 2 lane blocks below assume 8 x 8 tiles"
#endif
    uint lane = gl_LocalInvocationIndex;
    ivec2 local = ivec2((lane & 3u) | ((lane >> 1u) & 4u), ((lane >> 2u) & 1u) | ((lane >> 3u) & 6u));
    ivec2 pixel = ivec2(group % groupsX, group / groupsX) * ES_TRACE_GROUP_SIZE + local;
    if (pixel.x >= uImageSize.x || pixel.y >= uImageSize.y) return;

    EyeBlock eye = es_eye;
    vec2 chief = es_chiefSlope(eye.retina, vec2(pixel) + vec2(0.5f));
    // Angular size of the pixel along its chief ray: d(atan t) = dt / (1 + t²).
    float coneSpread = abs(eye.retina.x) / (1.0f + dot(chief, chief));
    uint pixelKey = es_hash2(uint(pixel.x) + uint(pixel.y) * uint(uImageSize.x), es_hash2(eye.frame.x, eye.frame.y));

    vec4 sum = vec4(0.0f);
    if (uMode == ES_TRACE_PINHOLE) {
        EyeRay ray = EyeRay(vec3(0.0f), normalize(vec3(chief, -1.0f)), 1.0f);
        sum = vec4(es_traceEyeRay(ray, pixel, true, coneSpread, pixelKey), 1.0f);
    } else {
        bool noLens = eye.lens == vec4(0.0f) && eye.design.x == ES_SPECTACLE_SINGLE;
        uint bands = max(min(eye.frame.w, uint(ES_MAX_LCA_BANDS)), 1u);
        // One flat loop over the pixel's samples k, their LCA bands b and each eye ray's tree, one
        // traced ray per pass: a lane whose tree ended (sky, a diffuse hit) starts its next eye ray
        // at once instead of idling until the other lanes of its SIMD vector finish theirs
        // (1.15–1.37× the frame on llvmpipe, docs/performance.md attempt 24). Each pixel's rays
        // and sums run in the same order as nested loops would run them.
        uint k = uSampleRange.x;
        uint b = 0u;
        bool working = k < uSampleRange.y;
        bool start = true;
        EyeSample pupilSample;
        bool chiefRay = false;
        uint key = 0u;
        vec3 bandWeight = vec3(0.0f);
        vec3 radiance = vec3(0.0f);
        vec3 treeRadiance = vec3(0.0f);
        EsPendingRay ray;
        bool usePrimary = false;
        EsHit primary = EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
        while (working) {
            if (start) {
                start = false;
                if (b == 0u) {
                    pupilSample = es_eyeSample(eye, k);
                    chiefRay = eye.sampling.x == ES_SAMPLER_PAPER && k == 0u && noLens && pupilSample.gradW == vec2(0.0f);
                    key = es_hash2(pixelKey, k);
                }
                EyeRay eyeRay = es_eyeRayForSample(eye, chief, pupilSample, b);
                bandWeight = (b < eye.frame.w) ? eye.lcaBands[b].yzw : vec3(1.0f);
                vec3 origin = (uEyeToWorld * vec4(eyeRay.origin, 1.0f)).xyz;
                vec3 dir = normalize(mat3(uEyeToWorld) * eyeRay.direction);
                usePrimary = false;
                primary = EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
                if (chiefRay) primary = es_gbufferHit(pixel, origin, dir, usePrimary);
                ray = es_treeRoot(origin, dir);
            }
            EsHit hit = usePrimary ? primary : es_traceClosest(ray.origin, ray.dir, 3.0e38f);
            usePrimary = false;
            es_raysCast += 1u;
            if (es_whittedStep(ray, treeRadiance, hit, uMaxDepth, coneSpread, key)) continue;
            radiance += bandWeight * treeRadiance;
            treeRadiance = vec3(0.0f);
            start = true;
            b += 1u;
            if (b == bands) {
                sum += vec4((pupilSample.weight * pupilSample.transmission) * radiance, pupilSample.weight);
                radiance = vec3(0.0f);
                b = 0u;
                k += 1u;
                working = k < uSampleRange.y;
            }
        }
    }
    imageStore(uAccumulation, pixel, imageLoad(uAccumulation, pixel) + sum);
    if (uCountRays != 0u) atomicAdd(es_rayCounter, es_raysCast);
}
