// Ray traversal of the scene's BVH — its four-wide nodes, or with ES_BVH_TWO_WIDE defined its
// two-wide ones (shared/scene_layout.h) — for every compute shader that
// traces rays (trace.comp, raycast.comp). #include it after nothing else; it includes the scene's
// buffers (scene_buffers.glsl).
//
// API (stable):
//   EsHit es_traceClosest(vec3 origin, vec3 dir, float tMax);
//   EsHit es_traceClosestRange(vec3 origin, vec3 dir, float tMin, float tMax);
//       The nearest triangle hit with tMin < t < tMax (es_traceClosest: tMin = 0). `dir` need not be
//       unit length; t is in units of |dir|. On a miss: hit = false, t = tMax, triangle =
//       ES_INVALID_INDEX. The hit point is origin + t·dir = (1 − u − v)·v0 + u·v1 + v·v2 of
//       es_triVerts[triangle] (triangles are two-sided).
//   bool es_traceAny(vec3 origin, vec3 dir, float tMax);
//   bool es_traceAnyRange(vec3 origin, vec3 dir, float tMin, float tMax);
//       Whether any triangle is hit with tMin < t < tMax (shadow rays; es_traceAny: tMin = 0).
//       Stops at the first hit found.
//
// Bounds (docs/design.md, "Untrusted data"): a fixed stack of ES_BVH_STACK_SIZE entries and at most ES_BVH_MAX_ITERATIONS
// node visits plus triangle tests per ray. Indices outside the bound buffers are skipped, so
// corrupt data gives a miss (or a wrong hit), never a read outside a buffer or a hang. The CPU
// validates every index before upload (bvh::validateGpuScene), so on real data none of this fires.
#ifndef EYESIM_BVH_TRAVERSE_GLSL
#define EYESIM_BVH_TRAVERSE_GLSL

// Votes across a SIMD group (a subgroup: llvmpipe's 8 lanes of one 256-bit vector, a GPU's warp)
// for the coherent bundle traversal below; without them the bundle entry points fall back to the
// single-ray traversal.
#extension GL_ARB_shader_group_vote : enable
#extension GL_ARB_shader_ballot : enable

#include "scene_buffers.glsl"
#include "shared/ray_box.h"

// Nodes and triangle vertices are fetched through RGBA32F buffer-texture views of their SSBOs
// (GpuSceneBuffers binds them): one vec4 texel fetch per 16 bytes. Measured on llvmpipe (see
// docs/performance.md) this is 1.4× faster than std430 buffer loads, which llvmpipe runs as one
// scalar load per lane and component. textureSize() bounds every index, like .length() would.
layout(binding = ES_TEXTURE_UNIT_BVH_NODES) uniform samplerBuffer es_nodeTexels;
layout(binding = ES_TEXTURE_UNIT_TRI_VERTS) uniform samplerBuffer es_triVertTexels;
layout(binding = ES_TEXTURE_UNIT_BVH_WIDE_NODES) uniform usamplerBuffer es_wideNodeTexels;

uint es_nodeCount() {
    return uint(textureSize(es_nodeTexels)) / 4u;
}

uint es_triangleCount() {
    return uint(textureSize(es_triVertTexels)) / 3u;
}

BvhNode es_fetchNode(uint index) {
    int base = int(index) * 4;
    vec4 a = texelFetch(es_nodeTexels, base);
    vec4 b = texelFetch(es_nodeTexels, base + 1);
    vec4 c = texelFetch(es_nodeTexels, base + 2);
    vec4 d = texelFetch(es_nodeTexels, base + 3);
    return BvhNode(a.xyz, floatBitsToUint(a.w), b.xyz, floatBitsToUint(b.w), c.xyz, floatBitsToUint(c.w), d.xyz,
                   floatBitsToUint(d.w));
}

TriVerts es_fetchTriangle(uint index) {
    int base = int(index) * 3;
    return TriVerts(texelFetch(es_triVertTexels, base), texelFetch(es_triVertTexels, base + 1),
                    texelFetch(es_triVertTexels, base + 2));
}

struct EsHit {
    float t;       // ray parameter of the hit (tMax on a miss)
    uint triangle; // leaf-order triangle index (ES_INVALID_INDEX on a miss)
    float u;       // barycentric weight of v1
    float v;       // barycentric weight of v2
    bool hit;
};

// A ray in the form traversal wants: origin, direction, the reciprocal direction for the slab
// test (shared/ray_box.h) and the watertight triangle test's axes and shear.
struct EsRay {
    vec3 origin;
    vec3 dir;
    vec3 invDir; // es_safeInverseDirection(dir)
    ivec3 axes;  // watertight test: kx, ky, kz (kz = the dominant axis of dir)
    vec3 shear;  // Sx = d[kx]/d[kz], Sy = d[ky]/d[kz], Sz = 1/d[kz]
};

EsRay es_makeRay(vec3 origin, vec3 dir) {
    vec3 a = abs(dir);
    int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    int kx = (kz + 1) % 3;
    int ky = (kx + 1) % 3;
    if (dir[kz] < 0.0f) {
        int swap = kx; // keep the winding, so the sign of det tells the face
        kx = ky;
        ky = swap;
    }
    vec3 shear = vec3(dir[kx] / dir[kz], dir[ky] / dir[kz], 1.0f / dir[kz]);
    return EsRay(origin, dir, es_safeInverseDirection(dir), ivec3(kx, ky, kz), shear);
}

// Entry and exit distance of the ray through box [bmin, bmax] clipped to [tMin, tMax]; the box is
// hit when x <= y. Conservative: the CPU traversal's test, shared/ray_box.h.
vec2 es_slab(EsRay ray, vec3 bmin, vec3 bmax, float tMin, float tMax) {
    return es_slabRange(ray.origin, ray.invDir, bmin, bmax, tMin, tMax);
}

// Watertight ray–triangle test (Woop, Benthin & Wald 2013, JCGT 2(1)), two-sided, the same
// arithmetic as the CPU traversal (bvh/traverse.cpp) without its double-precision fallback for
// edge functions that are exactly zero. Vertices are moved to the ray origin and sheared so the
// ray runs along +z; `precise` keeps the compiler from contracting the edge functions into fmas,
// so two triangles sharing an edge compute it identically and no ray slips between them.
// Returns (t, u, v) with hit point (1 − u − v)·v0 + u·v1 + v·v2; t is +inf on a miss.
// Measured against Möller–Trumbore: no slower on llvmpipe, and the 4 grazing-edge disagreements
// with Embree in 262,144 pinhole rays of the 1M-triangle scene drop to 0 (docs/performance.md).
vec3 es_intersectTriangle(EsRay ray, vec3 v0, vec3 v1, vec3 v2) {
    vec3 A = v0 - ray.origin;
    vec3 B = v1 - ray.origin;
    vec3 C = v2 - ray.origin;
    int kx = ray.axes.x;
    int ky = ray.axes.y;
    int kz = ray.axes.z;
    precise float ax = A[kx] - ray.shear.x * A[kz];
    precise float ay = A[ky] - ray.shear.y * A[kz];
    precise float bx = B[kx] - ray.shear.x * B[kz];
    precise float by = B[ky] - ray.shear.y * B[kz];
    precise float cx = C[kx] - ray.shear.x * C[kz];
    precise float cy = C[ky] - ray.shear.y * C[kz];
    precise float U = cx * by - cy * bx;
    precise float V = ax * cy - ay * cx;
    precise float W = bx * ay - by * ax;
    bool outside = (U < 0.0f || V < 0.0f || W < 0.0f) && (U > 0.0f || V > 0.0f || W > 0.0f);
    precise float det = U + V + W;
    precise float T = U * (ray.shear.z * A[kz]) + V * (ray.shear.z * B[kz]) + W * (ray.shear.z * C[kz]);
    float invDet = 1.0f / det;
    bool inside = !outside && det != 0.0f;
    return vec3(inside ? T * invDet : uintBitsToFloat(0x7F800000u), V * invDet, W * invDet);
}

// The triangle range [first, first + count) clipped to the triangles actually bound.
uvec2 es_leafRange(uint first, uint count, uint triCount) {
    uint begin = min(first, triCount);
    return uvec2(begin, begin + min(count, triCount - begin));
}

// Closest hit through the two-wide nodes. While-while traversal (Aila & Laine 2009,
// "Understanding the Efficiency of Ray Traversal on GPUs"): the inner loop descends until the ray
// has found a leaf it must test, then all leaf triangles of that node are intersected in one
// merged loop. Lanes of a SIMD group thus
// run the costly triangle loop together instead of each node visit paying for it; measured
// 2.2× faster than testing leaves inside the node loop (docs/performance.md).
EsHit es_traceClosestTwoWide(vec3 origin, vec3 dir, float tMin, float tMax) {
    EsHit best = EsHit(tMax, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    uint nodeCount = es_nodeCount();
    uint triCount = es_triangleCount();
    if (nodeCount == 0u || !(tMin < tMax)) return best;
    EsRay ray = es_makeRay(origin, dir);

    // Nodes still to visit with the distance at which the ray enters them, so a node behind the
    // closest hit found since it was pushed is dropped when popped.
    uint stackNode[ES_BVH_STACK_SIZE];
    float stackEnter[ES_BVH_STACK_SIZE];
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u; // node visits plus triangle tests, capped at ES_BVH_MAX_ITERATIONS
    bool done = false;
    while (!done && work < ES_BVH_MAX_ITERATIONS) {
        // Descend until a hit leaf is pending (or nothing is left).
        uvec2 leafA = uvec2(0u);
        uvec2 leafB = uvec2(0u);
        while (work < ES_BVH_MAX_ITERATIONS) {
            work += 1u;
            BvhNode n = es_fetchNode(node);
            vec2 left = es_slab(ray, n.leftMin, n.leftMax, tMin, best.t);
            vec2 right = es_slab(ray, n.rightMin, n.rightMax, tMin, best.t);
            bool hitLeft = left.x <= left.y;
            bool hitRight = right.x <= right.y;
            if (hitLeft && n.leftCount > 0u) leafA = es_leafRange(n.left, n.leftCount, triCount);
            if (hitRight && n.rightCount > 0u) leafB = es_leafRange(n.right, n.rightCount, triCount);
            bool enterLeft = hitLeft && n.leftCount == 0u && n.left < nodeCount;
            bool enterRight = hitRight && n.rightCount == 0u && n.right < nodeCount;
            if (enterLeft && enterRight) {
                // Both: the nearer next, the farther pushed (dropped if the stack is full).
                bool leftFirst = left.x <= right.x;
                node = leftFirst ? n.left : n.right;
                if (stackSize < ES_BVH_STACK_SIZE) {
                    stackNode[stackSize] = leftFirst ? n.right : n.left;
                    stackEnter[stackSize] = leftFirst ? right.x : left.x;
                    stackSize += 1;
                }
            } else if (enterLeft || enterRight) {
                node = enterLeft ? n.left : n.right;
            } else {
                // Neither: pop the next node the ray can still reach in front of the closest hit.
                done = true;
                while (stackSize > 0) {
                    stackSize -= 1;
                    if (stackEnter[stackSize] <= best.t) {
                        node = stackNode[stackSize];
                        done = false;
                        break;
                    }
                }
            }
            if (done || leafA.y > leafA.x || leafB.y > leafB.x) break;
        }

        // Intersect the pending leaves' triangles, both ranges in one loop.
        uint countA = leafA.y - leafA.x;
        uint total = countA + (leafB.y - leafB.x);
        work += total;
        for (uint k = 0u; k < total; ++k) {
            uint i = (k < countA) ? leafA.x + k : leafB.x + (k - countA);
            TriVerts tri = es_fetchTriangle(i);
            vec3 tuv = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
            if (tuv.x > tMin && tuv.x < best.t) best = EsHit(tuv.x, i, tuv.y, tuv.z, true);
        }
    }
    return best;
}

// Any hit: the same while-while loop without ordering, ending at the first triangle hit.
bool es_traceAnyTwoWide(vec3 origin, vec3 dir, float tMin, float tMax) {
    uint nodeCount = es_nodeCount();
    uint triCount = es_triangleCount();
    if (nodeCount == 0u || !(tMin < tMax)) return false;
    EsRay ray = es_makeRay(origin, dir);

    uint stackNode[ES_BVH_STACK_SIZE];
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u;
    bool done = false;
    while (!done && work < ES_BVH_MAX_ITERATIONS) {
        uvec2 leafA = uvec2(0u);
        uvec2 leafB = uvec2(0u);
        while (work < ES_BVH_MAX_ITERATIONS) {
            work += 1u;
            BvhNode n = es_fetchNode(node);
            vec2 left = es_slab(ray, n.leftMin, n.leftMax, tMin, tMax);
            vec2 right = es_slab(ray, n.rightMin, n.rightMax, tMin, tMax);
            bool hitLeft = left.x <= left.y;
            bool hitRight = right.x <= right.y;
            if (hitLeft && n.leftCount > 0u) leafA = es_leafRange(n.left, n.leftCount, triCount);
            if (hitRight && n.rightCount > 0u) leafB = es_leafRange(n.right, n.rightCount, triCount);
            bool enterLeft = hitLeft && n.leftCount == 0u && n.left < nodeCount;
            bool enterRight = hitRight && n.rightCount == 0u && n.right < nodeCount;
            if (enterLeft && enterRight) {
                node = n.left;
                if (stackSize < ES_BVH_STACK_SIZE) {
                    stackNode[stackSize] = n.right;
                    stackSize += 1;
                }
            } else if (enterLeft || enterRight) {
                node = enterLeft ? n.left : n.right;
            } else if (stackSize > 0) {
                stackSize -= 1;
                node = stackNode[stackSize];
            } else {
                done = true;
            }
            if (done || leafA.y > leafA.x || leafB.y > leafB.x) break;
        }

        uint countA = leafA.y - leafA.x;
        uint total = countA + (leafB.y - leafB.x);
        work += total;
        for (uint k = 0u; k < total; ++k) {
            uint i = (k < countA) ? leafA.x + k : leafB.x + (k - countA);
            TriVerts tri = es_fetchTriangle(i);
            float t = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz).x;
            if (t > tMin && t < tMax) return true;
        }
    }
    return false;
}

// Four-wide nodes (shared/scene_layout.h's BvhQuantNode; bvh/four_wide.h builds them from the
// two-wide tree): the same while-while loop, four slab tests per node from 4 texels (boxes
// quantised to a byte per plane: 1.07–1.09× the float boxes' 8 texels, attempt 18); the hit
// interior children sorted by entry distance (a sorting network) for closest hits, the nearest
// entered and the others pushed farthest first; up to four pending leaf ranges tested in one
// merged loop. For closest hits 0.96–1.26× the two-wide loop on llvmpipe (docs/performance.md,
// attempts 16–17: slower only on the 10k scene, whose tree is shallow), so it is their default;
// ES_BVH_TWO_WIDE selects the two-wide loop (for A/B runs). Any-hit queries stay on the
// two-wide loop: through the wide nodes they measured 0.85× (attempt 17).
uint es_wideNodeCount() {
    return uint(textureSize(es_wideNodeTexels)) / 4u;
}

void es_sortEntry(inout float ta, inout uint na, inout float tb, inout uint nb) {
    if (tb < ta) {
        float t = ta;
        ta = tb;
        tb = t;
        uint n = na;
        na = nb;
        nb = n;
    }
}

EsHit es_traceClosestWide(vec3 origin, vec3 dir, float tMin, float tMax) {
    EsHit best = EsHit(tMax, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    uint nodeCount = es_wideNodeCount();
    uint triCount = es_triangleCount();
    if (nodeCount == 0u || !(tMin < tMax)) return best;
    EsRay ray = es_makeRay(origin, dir);
    float never = uintBitsToFloat(0x7F800000u); // +inf: not entered

    uint stackNode[ES_BVH_STACK_SIZE];
    float stackEnter[ES_BVH_STACK_SIZE];
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u; // node visits plus triangle tests, capped at ES_BVH_MAX_ITERATIONS
    bool done = false;
    while (!done && work < ES_BVH_MAX_ITERATIONS) {
        // Descend until a hit leaf is pending (or nothing is left).
        uvec2 leaf0 = uvec2(0u), leaf1 = uvec2(0u), leaf2 = uvec2(0u), leaf3 = uvec2(0u);
        while (work < ES_BVH_MAX_ITERATIONS) {
            work += 1u;
            float t0 = never, t1 = never, t2 = never, t3 = never;
            uint n0 = 0u, n1 = 0u, n2 = 0u, n3 = 0u;
            // One quantised node (shared/scene_layout.h's BvhQuantNode): 4 texels for 4 boxes.
            int base = int(node) * 4;
            uvec4 head = texelFetch(es_wideNodeTexels, base);
            uvec4 qlo = texelFetch(es_wideNodeTexels, base + 1);
            uvec4 qhi = texelFetch(es_wideNodeTexels, base + 2);
            uvec4 qindex = texelFetch(es_wideNodeTexels, base + 3);
            vec3 qorigin = uintBitsToFloat(head.xyz);
            vec3 qscale = uintBitsToFloat(((uvec3(head.w) >> uvec3(0u, 8u, 16u)) & 0xFFu) << 23u); // 2^(e − 127)
            for (int c = 0; c < 4; ++c) {
                uint shift = 8u * uint(c);
                // q · scale is exact, so this is the box bvh::decodeQuantChild gives on the CPU.
                vec3 bmin = qorigin + vec3((qlo.xyz >> shift) & 0xFFu) * qscale;
                vec3 bmax = qorigin + vec3((qhi.xyz >> shift) & 0xFFu) * qscale;
                vec2 span = es_slab(ray, bmin, bmax, tMin, best.t);
                uint index = qindex[c];
                uint count = (qlo.w >> shift) & 0xFFu;
                bool hit = span.x <= span.y;
                uvec2 range = (hit && count > 0u) ? es_leafRange(index, count, triCount) : uvec2(0u);
                float enter = (hit && count == 0u && index < nodeCount) ? span.x : never;
                if (c == 0) { leaf0 = range; t0 = enter; n0 = index; }
                if (c == 1) { leaf1 = range; t1 = enter; n1 = index; }
                if (c == 2) { leaf2 = range; t2 = enter; n2 = index; }
                if (c == 3) { leaf3 = range; t3 = enter; n3 = index; }
            }
            // Nearest first (a sorting network; children not entered sort last at +inf).
            es_sortEntry(t0, n0, t1, n1);
            es_sortEntry(t2, n2, t3, n3);
            es_sortEntry(t0, n0, t2, n2);
            es_sortEntry(t1, n1, t3, n3);
            es_sortEntry(t1, n1, t2, n2);
            // Pushes beyond the stack are dropped (bvh/four_wide.h keeps every real tree inside it).
            if (t3 < never && stackSize < ES_BVH_STACK_SIZE) { stackNode[stackSize] = n3; stackEnter[stackSize] = t3; stackSize += 1; }
            if (t2 < never && stackSize < ES_BVH_STACK_SIZE) { stackNode[stackSize] = n2; stackEnter[stackSize] = t2; stackSize += 1; }
            if (t1 < never && stackSize < ES_BVH_STACK_SIZE) { stackNode[stackSize] = n1; stackEnter[stackSize] = t1; stackSize += 1; }
            if (t0 < never) {
                node = n0;
            } else {
                // No child entered: pop the next node the ray can still reach in front of the closest hit.
                done = true;
                while (stackSize > 0) {
                    stackSize -= 1;
                    if (stackEnter[stackSize] <= best.t) {
                        node = stackNode[stackSize];
                        done = false;
                        break;
                    }
                }
            }
            if (done || leaf0.y > leaf0.x || leaf1.y > leaf1.x || leaf2.y > leaf2.x || leaf3.y > leaf3.x) break;
        }

        // Intersect the pending leaves' triangles, all ranges in one loop.
        uint c0 = leaf0.y - leaf0.x, c1 = leaf1.y - leaf1.x, c2 = leaf2.y - leaf2.x, c3 = leaf3.y - leaf3.x;
        uint total = c0 + c1 + c2 + c3;
        work += total;
        for (uint k = 0u; k < total; ++k) {
            uint i;
            uint r = k;
            if (r < c0) i = leaf0.x + r;
            else if ((r -= c0) < c1) i = leaf1.x + r;
            else if ((r -= c1) < c2) i = leaf2.x + r;
            else i = leaf3.x + (r - c2);
            TriVerts tri = es_fetchTriangle(i);
            vec3 tuv = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
            if (tuv.x > tMin && tuv.x < best.t) best = EsHit(tuv.x, i, tuv.y, tuv.z, true);
        }
    }
    return best;
}

// The API: closest hits through the four-wide loop unless ES_BVH_TWO_WIDE is defined; any hits
// through the two-wide loop.
EsHit es_traceClosestRange(vec3 origin, vec3 dir, float tMin, float tMax) {
#ifdef ES_BVH_TWO_WIDE
    return es_traceClosestTwoWide(origin, dir, tMin, tMax);
#else
    return es_traceClosestWide(origin, dir, tMin, tMax);
#endif
}

EsHit es_traceClosest(vec3 origin, vec3 dir, float tMax) {
    return es_traceClosestRange(origin, dir, 0.0f, tMax);
}

bool es_traceAnyRange(vec3 origin, vec3 dir, float tMin, float tMax) {
    return es_traceAnyTwoWide(origin, dir, tMin, tMax);
}

bool es_traceAny(vec3 origin, vec3 dir, float tMax) {
    return es_traceAnyRange(origin, dir, 0.0f, tMax);
}


// ---------------------------------------------------------------------------------------------
// Coherent bundles (docs/performance.md, "Performance 2"): the invocations of one subgroup trace
// their rays together, as one packet (Wald et al. 2001; Embree's rtcIntersect16). The node
// index, the stack and every branch are uniform across the subgroup — decided by votes
// (anyInvocationARB) over the lanes' own slab tests — so each node and triangle is fetched once
// for the bundle at a uniform address, and no lane waits at a branch the others did not take.
// A child is entered when any lane's ray enters it; each lane keeps its own closest hit and
// culls with it; a popped node is skipped when no lane can still reach it in front of its hit.
// Same API and results as es_traceClosestRange / es_traceAnyRange (the same slab and triangle
// tests, on the union of the lanes' paths), for rays that are nearly coherent: a pixel's pupil
// rays, neighbouring pixels' rays of one pupil sample, their shadow rays to one light. Incoherent
// rays (mirror and glass bounces) should stay on the single-ray path, which visits only its own
// nodes. Lanes that are not active take no part. ES_NO_BUNDLES (a define) or a driver without the
// vote extensions makes these the single-ray functions.
#if defined(GL_ARB_shader_group_vote) && defined(GL_ARB_shader_ballot) && !defined(ES_NO_BUNDLES)
#define ES_HAVE_BUNDLES 1
#endif

#ifdef ES_HAVE_BUNDLES
// The bundle's node and triangle at a subgroup-uniform index.
#ifdef ES_BUNDLE_TEXEL_FETCH
BvhNode es_fetchBundleNode(uint index) { return es_fetchNode(index); }
TriVerts es_fetchBundleTriangle(uint index) { return es_fetchTriangle(index); }
#else
BvhNode es_fetchBundleNode(uint index) { return es_nodes[index]; }
TriVerts es_fetchBundleTriangle(uint index) { return es_triVerts[index]; }
#endif
#endif

EsHit es_traceClosestBundle(vec3 origin, vec3 dir, float tMin, float tMax) {
#ifndef ES_HAVE_BUNDLES
    return es_traceClosestRange(origin, dir, tMin, tMax);
#else
    const float negativeInfinity = uintBitsToFloat(0xFF800000u);
    const float infinity = uintBitsToFloat(0x7F800000u);
    uint nodeCount = es_nodeCount();
    uint triCount = es_triangleCount();
    // A lane with an empty range takes part with a closest hit at −∞: its slab tests never pass.
    bool valid = tMin < tMax;
    EsHit best = EsHit(valid ? tMax : negativeInfinity, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    EsRay ray = es_makeRay(origin, dir);

    uint stackNode[ES_BVH_STACK_SIZE];   // uniform
    float stackEnter[ES_BVH_STACK_SIZE]; // this lane's entry distance of that node (∞: not entered)
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u; // node visits plus triangle tests, capped at ES_BVH_MAX_ITERATIONS (uniform)
    while (nodeCount > 0u && work < ES_BVH_MAX_ITERATIONS) {
        work += 1u;
        BvhNode n = es_fetchBundleNode(node);
        vec2 left = es_slab(ray, n.leftMin, n.leftMax, tMin, best.t);
        vec2 right = es_slab(ray, n.rightMin, n.rightMax, tMin, best.t);
        bool hitLeft = left.x <= left.y;
        bool hitRight = right.x <= right.y;
        bool anyLeft = anyInvocationARB(hitLeft);
        bool anyRight = anyInvocationARB(hitRight);

        // Leaf children some lane enters: every lane tests their triangles.
        uvec2 leafA = (anyLeft && n.leftCount > 0u) ? es_leafRange(n.left, n.leftCount, triCount) : uvec2(0u);
        uvec2 leafB = (anyRight && n.rightCount > 0u) ? es_leafRange(n.right, n.rightCount, triCount) : uvec2(0u);
        uint countA = leafA.y - leafA.x;
        uint total = countA + (leafB.y - leafB.x);
        work += total;
        for (uint k = 0u; k < total; ++k) {
            uint i = (k < countA) ? leafA.x + k : leafB.x + (k - countA);
            TriVerts tri = es_fetchBundleTriangle(i);
            vec3 tuv = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
            if (tuv.x > tMin && tuv.x < best.t) best = EsHit(tuv.x, i, tuv.y, tuv.z, true);
        }

        bool enterLeft = anyLeft && n.leftCount == 0u && n.left < nodeCount;
        bool enterRight = anyRight && n.rightCount == 0u && n.right < nodeCount;
        if (enterLeft && enterRight) {
            // The nearer child for the first active lane first, the other pushed.
            bool leftFirst = readFirstInvocationARB((left.x <= right.x) ? 1u : 0u) != 0u;
            node = leftFirst ? n.left : n.right;
            if (stackSize < ES_BVH_STACK_SIZE) {
                stackNode[stackSize] = leftFirst ? n.right : n.left;
                stackEnter[stackSize] = leftFirst ? (hitRight ? right.x : infinity) : (hitLeft ? left.x : infinity);
                stackSize += 1;
            }
        } else if (enterLeft || enterRight) {
            node = enterLeft ? n.left : n.right;
        } else {
            // Pop the next node some lane can still reach in front of its closest hit.
            bool found = false;
            while (stackSize > 0) {
                stackSize -= 1;
                if (anyInvocationARB(stackEnter[stackSize] <= best.t)) {
                    node = stackNode[stackSize];
                    found = true;
                    break;
                }
            }
            if (!found) break;
        }
    }
    if (!valid) best = EsHit(tMax, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    return best;
#endif
}

bool es_traceAnyBundle(vec3 origin, vec3 dir, float tMin, float tMax) {
#ifndef ES_HAVE_BUNDLES
    return es_traceAnyRange(origin, dir, tMin, tMax);
#else
    const float negativeInfinity = uintBitsToFloat(0xFF800000u);
    uint nodeCount = es_nodeCount();
    uint triCount = es_triangleCount();
    bool occluded = false;
    // A lane that is done (occluded, or an empty range) keeps a limit of −∞ and votes no.
    float limit = (tMin < tMax) ? tMax : negativeInfinity;
    EsRay ray = es_makeRay(origin, dir);

    uint stackNode[ES_BVH_STACK_SIZE];
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u;
    while (nodeCount > 0u && work < ES_BVH_MAX_ITERATIONS && anyInvocationARB(limit > negativeInfinity)) {
        work += 1u;
        BvhNode n = es_fetchBundleNode(node);
        vec2 left = es_slab(ray, n.leftMin, n.leftMax, tMin, limit);
        vec2 right = es_slab(ray, n.rightMin, n.rightMax, tMin, limit);
        bool anyLeft = anyInvocationARB(left.x <= left.y);
        bool anyRight = anyInvocationARB(right.x <= right.y);

        uvec2 leafA = (anyLeft && n.leftCount > 0u) ? es_leafRange(n.left, n.leftCount, triCount) : uvec2(0u);
        uvec2 leafB = (anyRight && n.rightCount > 0u) ? es_leafRange(n.right, n.rightCount, triCount) : uvec2(0u);
        uint countA = leafA.y - leafA.x;
        uint total = countA + (leafB.y - leafB.x);
        work += total;
        for (uint k = 0u; k < total; ++k) {
            uint i = (k < countA) ? leafA.x + k : leafB.x + (k - countA);
            TriVerts tri = es_fetchBundleTriangle(i);
            float t = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz).x;
            if (t > tMin && t < limit) {
                occluded = true;
                limit = negativeInfinity;
            }
        }

        bool enterLeft = anyLeft && n.leftCount == 0u && n.left < nodeCount;
        bool enterRight = anyRight && n.rightCount == 0u && n.right < nodeCount;
        if (enterLeft && enterRight) {
            node = n.left;
            if (stackSize < ES_BVH_STACK_SIZE) {
                stackNode[stackSize] = n.right;
                stackSize += 1;
            }
        } else if (enterLeft || enterRight) {
            node = enterLeft ? n.left : n.right;
        } else if (stackSize > 0) {
            stackSize -= 1;
            node = stackNode[stackSize];
        } else {
            break;
        }
    }
    return occluded;
#endif
}

#endif
