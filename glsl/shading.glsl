// Whitted shading (Whitted 1980) of the scene's SSBOs, iterative (GLSL has no recursion): direct
// light with shadow rays to point, directional and spot lights and stratified samples of
// rectangular area lights, Blinn-Phong specular, textures, ambient light, mirror reflection and
// dielectric reflection + refraction weighted by the exact Fresnel equations, to a depth limit.
// Radiance is linear RGB in the scene's units. #include after bvh_traverse.glsl.
#ifndef EYESIM_SHADING_GLSL
#define EYESIM_SHADING_GLSL

#include "bvh_traverse.glsl"
#include "shared/eye_rays.h"
#include "shared/pass_layout.h"

// The scene's texture array viewed as plain RGBA8 (engine/render/gpu_scene_buffers.cpp makes the
// view), so texels at full resolution can be decoded with the exact IEC 61966-2-1 curve: drivers'
// sRGB texture decode may approximate it (llvmpipe's is off by up to ~1e-3).
layout(binding = ES_TEXTURE_UNIT_SCENE_UNORM) uniform sampler2DArray es_sceneTexturesUnorm;
// The sRGB decode of each 8-bit code 0…255, computed in double precision on the CPU (GLSL pow
// may be approximate too): entry i is in es_srgbTable[i / 4][i % 4].
layout(std140, binding = ES_BINDING_SRGB_TABLE) uniform EsSrgbTable {
    vec4 es_srgbTable[64];
};

vec3 es_srgbDecode8(vec3 unorm) {
    uvec3 code = uvec3(clamp(unorm, 0.0f, 1.0f) * 255.0f + 0.5f);
    return vec3(es_srgbTable[code.x >> 2u][code.x & 3u], es_srgbTable[code.y >> 2u][code.y & 3u],
                es_srgbTable[code.z >> 2u][code.z & 3u]);
}

// Pending rays of one pixel sample's ray tree: ES_WHITTED_STACK entries (shared/pass_layout.h).
// Branches whose weight falls below this contribute nothing visible and are not traced.
#define ES_MIN_THROUGHPUT 1e-4f

// Rays this invocation has traced through the BVH or taken from the G-buffer (eye, shadow and
// secondary rays); trace.comp adds it to the ray counter when asked to.
uint es_raysCast = 0u;

// What a ray sees where nothing is hit: the background, blended from straight down to straight up.
vec3 es_skyRadiance(vec3 dir) {
    float up = clamp(0.5f + 0.5f * dir.y / max(length(dir), 1e-30f), 0.0f, 1.0f);
    SceneGlobals globals = es_loadGlobals();
    return mix(globals.skyBottom.rgb, globals.skyTop.rgb, up);
}

// The shading frame at a ray hit.
struct EsSurface {
    vec3 position;        // world, on the triangle
    vec3 normal;          // unit geometric normal, on the side the ray came from
    vec3 shadingNormal;   // unit interpolated normal, same side as `normal`
    vec2 uv;              // interpolated texture coordinates
    uint material;        // index into the materials (ES_INVALID_INDEX when out of range)
    bool backFace;        // the ray met the side the vertex normals point away from
    float textureLod;     // mip level of the ray's footprint (ray cones)
    float offset;         // distance along `normal` that moves a new ray off the surface
};

// The surface where `dir` from `origin` hits triangle `hit`. `coneWidth` is the ray's footprint
// width at the hit (metres); the texture LOD follows Akenine-Möller et al. 2019, "Texture Level of
// Detail Strategies for Real-Time Ray Tracing" (ray cones): λ = Δ0 + log2(width / |n·d|),
// Δ0 = ½·log2(texel-space area / world area of the triangle).
EsSurface es_surfaceAt(EsHit hit, vec3 origin, vec3 dir, float coneWidth) {
    TriVerts v = es_fetchTriangle(hit.triangle);
    TriNormals n = es_loadTriNormals(hit.triangle);
    TriUVs t = es_loadTriUVs(hit.triangle);
    float w0 = 1.0f - hit.u - hit.v;
    vec3 unitDir = normalize(dir);

    EsSurface s;
    s.position = w0 * v.v0.xyz + hit.u * v.v1.xyz + hit.v * v.v2.xyz;
    vec3 cross12 = cross(v.v1.xyz - v.v0.xyz, v.v2.xyz - v.v0.xyz);
    vec3 ng = normalize(cross12);
    vec3 ns = w0 * n.n0.xyz + hit.u * n.n1.xyz + hit.v * n.n2.xyz;
    ns = (dot(ns, ns) > 1e-20f) ? normalize(ns) : ng;
    if (dot(ng, ns) < 0.0f) ng = -ng; // the vertex normals say which side is the front
    s.backFace = dot(ng, unitDir) > 0.0f;
    if (s.backFace) {
        ng = -ng;
        ns = -ns;
    }
    s.normal = ng;
    s.shadingNormal = ns;
    s.uv = w0 * t.uv01.xy + hit.u * t.uv01.zw + hit.v * t.uv2.xy;
    TriInfo info = es_loadTriInfo(hit.triangle);
    s.material = (info.material < es_materialCount()) ? info.material : ES_INVALID_INDEX;

    s.textureLod = 0.0f;
    if (s.material != ES_INVALID_INDEX) {
        Material m = es_loadMaterial(s.material);
        vec2 texSize = vec2(textureSize(es_sceneTextures, 0).xy);
        vec2 d1 = (t.uv01.zw - t.uv01.xy) * m.uvTransform.xy * texSize;
        vec2 d2 = (t.uv2.xy - t.uv01.xy) * m.uvTransform.xy * texSize;
        float texelArea = abs(d1.x * d2.y - d1.y * d2.x);
        float worldArea = length(cross12);
        float cosine = abs(dot(ng, unitDir));
        if (texelArea > 0.0f && worldArea > 0.0f && cosine > 0.0f && coneWidth > 0.0f)
            s.textureLod = max(0.0f, 0.5f * log2(texelArea / worldArea) + log2(coneWidth / cosine));
    }
    // Scale-relative self-intersection offset.
    float scale = max(max(abs(s.position.x), abs(s.position.y)), max(abs(s.position.z), 1.0f));
    s.offset = 2e-5f * scale;
    return s;
}

// Bilinear filtering in linear light at full resolution, with the exact sRGB decode of each
// texel, wrapping like GL_REPEAT inside the texture's own rectangle of the layer: `uv01` is
// fract(uv), `uvTransform` the material's (rectangle size and origin as fractions of the layer).
// The wrap is written without `%` on negative numbers, whose result GLSL leaves undefined (llvmpipe
// wraps -1 to the middle of the texture, so a picture's left and bottom edges showed its centre).
vec3 es_textureExact(vec2 uv01, vec4 uvTransform, uint layer) {
    vec2 layerSize = vec2(textureSize(es_sceneTexturesUnorm, 0).xy);
    ivec2 rect = max(ivec2(round(uvTransform.xy * layerSize)), ivec2(1));
    ivec2 origin = ivec2(round(uvTransform.zw * layerSize));
    vec2 texel = uv01 * vec2(rect) - vec2(0.5f);
    ivec2 i0 = ivec2(floor(texel));
    vec2 f = texel - vec2(i0);
    vec3 c[4];
    for (int k = 0; k < 4; ++k) {
        ivec2 i = i0 + ivec2(k & 1, k >> 1); // in [-1, rect] for uv01 in [0, 1)
        i += ivec2(lessThan(i, ivec2(0))) * rect;
        i -= ivec2(greaterThanEqual(i, rect)) * rect;
        i = clamp(i, ivec2(0), rect - ivec2(1)); // NaN or out-of-range uv: stay inside the rectangle
        c[k] = es_srgbDecode8(texelFetch(es_sceneTexturesUnorm, ivec3(origin + i, int(layer)), 0).rgb);
    }
    return mix(mix(c[0], c[1], f.x), mix(c[2], c[3], f.x), f.y);
}

// The material's albedo at the surface: diffuse colour times the (sRGB-decoded) texture. Where the
// footprint is about a texel or less (magnification, a picture seen 1:1: LOD below a quarter
// level, as rounding leaves 1:1 views) the exact decode at full resolution; minified, the
// hardware's trilinear filter over the mip chain.
vec3 es_surfaceColour(Material m, EsSurface s, vec3 baseColour) {
    if (m.textureLayer == ES_NO_TEXTURE) return baseColour;
    vec2 uv01 = fract(s.uv);
    if (s.textureLod < 0.25f) return baseColour * es_textureExact(uv01, m.uvTransform, m.textureLayer);
    vec2 uv = uv01 * m.uvTransform.xy + m.uvTransform.zw;
    return baseColour * textureLod(es_sceneTextures, vec3(uv, float(m.textureLayer)), s.textureLod).rgb;
}

// Unpolarised Fresnel reflectance of a dielectric interface (Born & Wolf; as in pbrt-v4
// FrDielectric). cosI = cosine of the incident angle (> 0), eta = n_transmitted / n_incident.
float es_fresnelDielectric(float cosI, float eta) {
    float sin2T = (1.0f - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0f) return 1.0f; // total internal reflection
    float cosT = sqrt(1.0f - sin2T);
    float rParallel = (eta * cosI - cosT) / (eta * cosI + cosT);
    float rPerpendicular = (cosI - eta * cosT) / (cosI + eta * cosT);
    return 0.5f * (rParallel * rParallel + rPerpendicular * rPerpendicular);
}

// Diffuse + normalised Blinn-Phong BRDF times cos θ_i (Akenine-Möller, Haines & Hoffman,
// Real-Time Rendering 4th ed. §9.8: specular ∝ (s + 8)/(8π)·(n·h)^s). Returns 0 below the horizon.
vec3 es_brdfCos(Material m, vec3 albedo, EsSurface s, vec3 toEye, vec3 toLight) {
    float cosI = dot(s.shadingNormal, toLight);
    if (cosI <= 0.0f || dot(s.normal, toLight) <= 0.0f) return vec3(0.0f);
    vec3 result = albedo * (cosI / ES_PI);
    if (m.shininess > 0.0f && (m.specular.r > 0.0f || m.specular.g > 0.0f || m.specular.b > 0.0f)) {
        vec3 h = normalize(toEye + toLight);
        float nh = max(dot(s.shadingNormal, h), 0.0f);
        result += m.specular * ((m.shininess + 8.0f) / (8.0f * ES_PI)) * pow(nh, m.shininess) * cosI;
    }
    return result;
}

// Whether the segment from the surface towards `toLight` is blocked before `distanceToLight`.
bool es_shadowed(EsSurface s, vec3 toLight, float distanceToLight) {
    es_raysCast += 1u;
    vec3 origin = s.position + s.normal * s.offset;
    return es_traceAnyRange(origin, toLight, 0.0f, distanceToLight - 2.0f * s.offset);
}

// Reflected radiance from every light, with shadow rays. `key` decorrelates the area-light samples
// of different pixels, samples, frames and bounces (deterministic for a given key). Every kind of
// light reaches one shadow-ray call, so the any-hit traversal is inlined once and the lanes of a
// SIMD vector run it together whatever light each is on (1.07–1.08× the frame against a call per
// kind, docs/performance.md attempt 20).
vec3 es_directLight(Material m, vec3 albedo, EsSurface s, vec3 toEye, uint key) {
    vec3 result = vec3(0.0f);
    uint lightCount = min(es_loadGlobals().counts.w, es_lightCount());
    for (uint i = 0u; i < lightCount; ++i) {
        Light light = es_loadLight(i);
        bool rect = light.type == ES_LIGHT_RECT;
        uint count = rect ? clamp(light.samples, 1u, 256u) : 1u;
        uint cols = uint(ceil(sqrt(float(count))));
        uint rows = (count + cols - 1u) / cols;
        vec3 lightNormal = normalize(light.direction);
        float area = rect ? length(cross(light.edgeU, light.edgeV)) : 0.0f;
        vec3 sum = vec3(0.0f);
        for (uint k = 0u; k < count; ++k) {
            // Where this light (sample) is seen from the surface, and what it delivers there.
            // The same arithmetic, in the same order, as one branch per light type would do.
            vec3 toLight;
            float dist;
            float factor; // irradiance ÷ intensity per unit BRDF·cos (rect lights: before the area weight)
            if (light.type == ES_LIGHT_DIRECTIONAL) {
                toLight = -lightNormal;
                dist = 3.0e38f;
                factor = 1.0f;
            } else if (rect) {
                uint h = es_hash2(key, i * 977u + k);
                vec2 jitter = vec2(es_unitFloat(h), es_unitFloat(es_hash(h)));
                vec2 ab = (vec2(float(k % cols), float(k / cols)) + jitter) / vec2(float(cols), float(rows));
                vec3 toLightVec = light.position + ab.x * light.edgeU + ab.y * light.edgeV - s.position;
                float dist2 = dot(toLightVec, toLightVec);
                dist = sqrt(dist2);
                toLight = toLightVec / dist;
                float cosLight = dot(lightNormal, -toLight);
                factor = (dist2 > 0.0f && cosLight > 0.0f) ? cosLight / dist2 : 0.0f;
            } else {
                vec3 toLightVec = light.position - s.position;
                dist = length(toLightVec);
                toLight = toLightVec / dist;
                float cone = 1.0f;
                if (light.type == ES_LIGHT_SPOT) {
                    float cosAxis = dot(-toLight, lightNormal);
                    cone = (light.cosInner > light.cosOuter) ? smoothstep(light.cosOuter, light.cosInner, cosAxis)
                                                              : step(light.cosOuter, cosAxis);
                }
                factor = (dist > 0.0f && cone > 0.0f) ? cone / (dist * dist) : 0.0f;
            }
            if (!(factor > 0.0f)) continue;
            vec3 f = es_brdfCos(m, albedo, s, toEye, toLight);
            // One shadow-ray site for every kind of light: the SIMD lanes trace together.
            if (f != vec3(0.0f) && !es_shadowed(s, toLight, dist)) {
                if (rect) sum += f * factor;
                else result += f * light.intensity * factor;
            }
        }
        if (rect) result += sum * light.intensity * (area / float(count));
    }
    return result;
}

// One entry of the ray tree still to trace.
struct EsPendingRay {
    vec3 origin;
    vec3 dir;        // unit
    vec3 throughput; // product of the reflectances/transmittances along the way
    float pathLength;
    uint depth;      // 0 = primary
};

// The ray tree's pending rays: the refractions waiting behind glass's reflections (private to
// the invocation, like every global; es_whittedStep pushes and pops, whoever starts a tree
// empties it).
EsPendingRay es_treeStack[ES_WHITTED_STACK];
int es_treeStackSize = 0;

// One step of Whitted's ray tree to `maxDepth` bounces: adds what `ray`, which met `hit` (traced
// by the caller, or the G-buffer's), contributes to `radiance`, then sets `ray` to the next ray of
// the tree and returns true, or returns false when the tree is done. `coneSpread` is the pixel's
// footprint angle (radians) for texture LOD; `key` decorrelates area-light samples. The branch
// that continues a ray (a mirror's reflection; glass's reflection, or its refraction when there is
// no reflection) stays in registers; only the refraction waiting behind a reflection goes on
// es_treeStack, which llvmpipe reads and writes per lane (1.05–1.06× the frame against pushing
// and popping every ray, docs/performance.md attempt 21).
bool es_whittedStep(inout EsPendingRay ray, inout vec3 radiance, EsHit hit, uint maxDepth, float coneSpread, uint key) {
    bool haveNext = false;
    EsPendingRay next = ray;
    do {
        if (!hit.hit || hit.triangle >= es_triangleCount()) {
            radiance += ray.throughput * es_skyRadiance(ray.dir);
            break;
        }
        float pathLength = ray.pathLength + hit.t;
        EsSurface s = es_surfaceAt(hit, ray.origin, ray.dir, coneSpread * pathLength);
        if (s.material == ES_INVALID_INDEX) break;
        Material m = es_loadMaterial(s.material);
        bool twoSided = (m.flags & ES_MATERIAL_TWO_SIDED) != 0u;
        bool dielectric = (m.flags & ES_MATERIAL_DIELECTRIC) != 0u;
        // The back of a one-sided surface is black (glass has two sides by nature).
        if (s.backFace && !twoSided && !dielectric) break;
        if ((m.flags & ES_MATERIAL_UNLIT) != 0u) {
            radiance += ray.throughput * es_surfaceColour(m, s, m.emission);
            break;
        }
        radiance += ray.throughput * m.emission;
        bool canBounce = ray.depth < maxDepth;
        uint childDepth = ray.depth + 1u;
        if ((m.flags & ES_MATERIAL_MIRROR) != 0u) {
            vec3 throughput = ray.throughput * m.reflectance;
            if (canBounce && max(throughput.r, max(throughput.g, throughput.b)) > ES_MIN_THROUGHPUT) {
                next = EsPendingRay(s.position + s.normal * s.offset, reflect(ray.dir, s.shadingNormal), throughput,
                                    pathLength, childDepth);
                haveNext = true;
            }
            break;
        }
        if (dielectric) {
            // Entering from the front: n_t / n_i = ior; leaving: 1 / ior.
            float eta = s.backFace ? 1.0f / m.ior : m.ior;
            float cosI = clamp(-dot(ray.dir, s.shadingNormal), 0.0f, 1.0f);
            float fresnel = es_fresnelDielectric(cosI, eta);
            vec3 reflected = ray.throughput * (fresnel * m.reflectance);
            vec3 transmitted = ray.throughput * (1.0f - fresnel);
            if (canBounce && max(transmitted.r, max(transmitted.g, transmitted.b)) > ES_MIN_THROUGHPUT) {
                vec3 refracted = refract(ray.dir, s.shadingNormal, 1.0f / eta);
                if (dot(refracted, refracted) > 0.0f) {
                    next = EsPendingRay(s.position - s.normal * s.offset, normalize(refracted), transmitted, pathLength,
                                        childDepth);
                    haveNext = true;
                }
            }
            if (canBounce && max(reflected.r, max(reflected.g, reflected.b)) > ES_MIN_THROUGHPUT) {
                // The reflection is traced first; the refraction waits on the stack.
                if (haveNext && es_treeStackSize < ES_WHITTED_STACK) {
                    es_treeStack[es_treeStackSize] = next;
                    es_treeStackSize += 1;
                }
                next = EsPendingRay(s.position + s.normal * s.offset, reflect(ray.dir, s.shadingNormal), reflected,
                                    pathLength, childDepth);
                haveNext = true;
            }
            break;
        }
        // Diffuse + Blinn-Phong: ambient plus every light's direct contribution.
        vec3 albedo = es_surfaceColour(m, s, m.diffuse);
        vec3 toEye = -ray.dir;
        vec3 local = albedo * es_loadGlobals().ambient.rgb + es_directLight(m, albedo, s, toEye, es_hash2(key, ray.depth));
        radiance += ray.throughput * local;
    } while (false);
    if (haveNext) {
        ray = next;
        return true;
    }
    if (es_treeStackSize > 0) {
        es_treeStackSize -= 1;
        ray = es_treeStack[es_treeStackSize];
        return true;
    }
    return false;
}

// The first ray of a tree along (origin, dir).
EsPendingRay es_treeRoot(vec3 origin, vec3 dir) {
    es_treeStackSize = 0;
    return EsPendingRay(origin, normalize(dir), vec3(1.0f), 0.0f, 0u);
}

// The radiance arriving along (origin, dir): the whole tree of es_whittedStep. `primary` is the
// primary ray's hit when the caller already has it (the G-buffer), else a hit with hit == false
// and triangle == ES_INVALID_INDEX to trace; `havePrimary` says which.
vec3 es_whittedRadiance(vec3 origin, vec3 dir, bool havePrimary, EsHit primary, uint maxDepth,
                        float coneSpread, uint key) {
    EsPendingRay ray = es_treeRoot(origin, dir);
    vec3 radiance = vec3(0.0f);
    bool usePrimary = havePrimary;
    bool more = true;
    while (more) {
        EsHit hit = usePrimary ? primary : es_traceClosest(ray.origin, ray.dir, 3.0e38f);
        usePrimary = false;
        es_raysCast += 1u;
        more = es_whittedStep(ray, radiance, hit, maxDepth, coneSpread, key);
    }
    return radiance;
}

#endif
