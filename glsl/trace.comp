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
// pixel's result depends only on its own samples, never on how the frame was cut. Inside a tile,
// each block of 8 pixels (4 × 2) and its samples are dealt to 8 invocations, each tracing its
// share of them in one flat loop (main(), below); the 8 lanes' sums of a pixel are added in lane
// order, so the result is deterministic for given inputs and sample range.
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
// (so t, u, v are the traversal's). `valid` is true with a miss when the rasteriser saw nothing
// (sky), and false when the triangle index is out of range or the exact test misses by rounding
// on an edge: the caller then traverses.
EsHit es_gbufferHit(ivec2 pixel, vec3 origin, vec3 dir, out bool valid) {
    uint id = imageLoad(uGBufferIds, pixel).x;
    valid = true;
    if (id == 0u) return EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    uint triangle = id - 1u;
    if (triangle >= es_triangleCount()) {
        valid = false;
        return EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    }
    TriVerts v = es_fetchTriangle(triangle);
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

// Tile pixel t (0–63) in tile coordinates: x from bits 0, 1, 3 of t and y from bits 2, 4, 5, so
// pixels 8·blk … 8·blk + 7 form a 4 × 2 block (attempt 22 in docs/performance.md: neighbours
// rather than a row of 8 keep a SIMD vector's rays closer together).
#if ES_TRACE_GROUP_SIZE != 8
#error "the 4 x 2 pixel blocks below assume 8 x 8 tiles"
#endif
ivec2 es_tilePixel(uint t) {
    return ivec2((t & 3u) | ((t >> 1u) & 4u), ((t >> 2u) & 1u) | ((t >> 3u) & 6u));
}

shared vec4 es_partial[64][8]; // [tile pixel][sample lane]: each lane's sum over its samples

// What every ray of a pixel shares: its chief ray's slope, its footprint angle along that ray
// (d(atan t) = dt / (1 + t²), for texture LOD) and the key that decorrelates its samples.
struct EsPixel {
    vec2 chief;
    float coneSpread;
    uint key;
};

EsPixel es_pixelSetup(EyeBlock eye, ivec2 pixel) {
    vec2 chief = es_chiefSlope(eye.retina, vec2(pixel) + vec2(0.5f));
    return EsPixel(chief, abs(eye.retina.x) / (1.0f + dot(chief, chief)),
                   es_hash2(uint(pixel.x) + uint(pixel.y) * uint(uImageSize.x), es_hash2(eye.frame.x, eye.frame.y)));
}

void main() {
    uint groupsX = (uint(uImageSize.x) + uint(ES_TRACE_GROUP_SIZE) - 1u) / uint(ES_TRACE_GROUP_SIZE);
    uint group = uGroupFirst + gl_WorkGroupID.x;
    ivec2 tile = ivec2(group % groupsX, group / groupsX) * ES_TRACE_GROUP_SIZE;
    uint inv = gl_LocalInvocationIndex;
    EyeBlock eye = es_eye;
    if (uMode == ES_TRACE_PINHOLE) {
        ivec2 pixel = tile + es_tilePixel(inv);
        if (pixel.x >= uImageSize.x || pixel.y >= uImageSize.y) return;
        EsPixel px = es_pixelSetup(eye, pixel);
        EyeRay ray = EyeRay(vec3(0.0f), normalize(vec3(px.chief, -1.0f)), 1.0f);
        vec4 sum = vec4(es_traceEyeRay(ray, pixel, true, px.coneSpread, px.key), 1.0f);
        imageStore(uAccumulation, pixel, imageLoad(uAccumulation, pixel) + sum);
        if (uCountRays != 0u) atomicAdd(es_rayCounter, es_raysCast);
        return;
    }
    // The block's 8 pixels × S samples, pixel-major, are dealt to its 8 invocations in turn:
    // invocation 8·blk + lane takes items lane, lane + 8, lane + 16, …, so a SIMD vector's 8 lanes
    // trace 8 consecutive items — mostly one pixel's consecutive pupil rays, more coherent than
    // one sample of 8 pixels — and every lane has the same number of samples whatever S is
    // (1.06–1.12× the frame at 17 samples, 1.14–1.24× at 16, docs/performance.md attempt 27).
    // Each lane keeps its own sum per pixel.
    //
    // Each lane runs its items, their LCA bands b and each eye ray's tree in one flat loop, one
    // traced ray per pass: a lane whose tree ended (sky, a diffuse hit) starts its next eye ray at
    // once instead of idling until the other lanes of its SIMD vector finish theirs (1.15–1.37×
    // the frame on llvmpipe, attempt 24).
    uint sampleLane = inv & 7u;
    uint blk = inv >> 3u;
    for (uint l = 0u; l < 8u; ++l) es_partial[inv][l] = vec4(0.0f);
    barrier();
    bool noLens = eye.lens == vec4(0.0f) && eye.design.x == ES_SPECTACLE_SINGLE;
    uint bands = max(min(eye.frame.w, uint(ES_MAX_LCA_BANDS)), 1u);
    uint S = uSampleRange.y > uSampleRange.x ? uSampleRange.y - uSampleRange.x : 0u;
    uint items = 8u * S;
    uint item = sampleLane;
    uint current = ES_INVALID_INDEX; // the tile pixel whose sum `partial` holds
    bool inBounds = false;
    ivec2 pixel = ivec2(0);
    EsPixel px = EsPixel(vec2(0.0f), 0.0f, 0u);
    uint k = 0u;
    uint b = 0u;
    bool itemStart = true;
    bool start = true;
    EyeSample pupilSample;
    bool chiefRay = false;
    uint key = 0u;
    vec3 bandWeight = vec3(0.0f);
    vec3 radiance = vec3(0.0f);
    vec3 treeRadiance = vec3(0.0f);
    vec4 partial = vec4(0.0f);
    EsPendingRay ray;
    bool usePrimary = false;
    EsHit primary = EsHit(3.0e38f, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    while (item < items) {
        if (itemStart) {
            itemStart = false;
            uint t = blk * 8u + item / S;
            if (t != current) {
                if (current != ES_INVALID_INDEX) es_partial[current][sampleLane] = partial;
                partial = vec4(0.0f);
                current = t;
                pixel = tile + es_tilePixel(t);
                inBounds = pixel.x < uImageSize.x && pixel.y < uImageSize.y;
                px = es_pixelSetup(eye, pixel);
            }
            if (!inBounds) {
                item += 8u;
                itemStart = true;
                continue;
            }
            k = uSampleRange.x + item % S;
            b = 0u;
            start = true;
        }
        if (start) {
            start = false;
            if (b == 0u) {
                pupilSample = es_eyeSample(eye, k);
                chiefRay = eye.sampling.x == ES_SAMPLER_PAPER && k == 0u && noLens && pupilSample.gradW == vec2(0.0f);
                key = es_hash2(px.key, k);
            }
            EyeRay eyeRay = es_eyeRayForSample(eye, px.chief, pupilSample, b);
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
        if (es_whittedStep(ray, treeRadiance, hit, uMaxDepth, px.coneSpread, key)) continue;
        radiance += bandWeight * treeRadiance;
        treeRadiance = vec3(0.0f);
        start = true;
        b += 1u;
        if (b == bands) {
            partial += vec4((pupilSample.weight * pupilSample.transmission) * radiance, pupilSample.weight);
            radiance = vec3(0.0f);
            item += 8u;
            itemStart = true;
        }
    }
    if (current != ES_INVALID_INDEX) es_partial[current][sampleLane] = partial;
    barrier();
    // Invocation t adds tile pixel t's 8 lane sums, in lane order.
    ivec2 own = tile + es_tilePixel(inv);
    if (own.x < uImageSize.x && own.y < uImageSize.y) {
        vec4 sum = vec4(0.0f);
        for (uint l = 0u; l < 8u; ++l) sum += es_partial[inv][l];
        imageStore(uAccumulation, own, imageLoad(uAccumulation, own) + sum);
    }
    if (uCountRays != 0u) atomicAdd(es_rayCounter, es_raysCast);
}
