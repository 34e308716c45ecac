// Ray traversal of the scene's two-wide BVH (shared/scene_layout.h), for every compute shader that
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
// Bounds (SPEC §3): a fixed stack of ES_BVH_STACK_SIZE entries and at most ES_BVH_MAX_ITERATIONS
// node visits plus triangle tests per ray. Indices outside the bound buffers are skipped, so
// corrupt data gives a miss (or a wrong hit), never a read outside a buffer or a hang. The CPU
// validates every index before upload (bvh::validateGpuScene), so on real data none of this fires.
#ifndef EYESIM_BVH_TRAVERSE_GLSL
#define EYESIM_BVH_TRAVERSE_GLSL

#include "scene_buffers.glsl"

struct EsHit {
    float t;       // ray parameter of the hit (tMax on a miss)
    uint triangle; // leaf-order triangle index (ES_INVALID_INDEX on a miss)
    float u;       // barycentric weight of v1
    float v;       // barycentric weight of v2
    bool hit;
};

// A ray in the form traversal wants: origin, direction, the reciprocal direction and
// origin·reciprocal, so a slab test is one fma per axis and side.
struct EsRay {
    vec3 origin;
    vec3 dir;
    vec3 invDir;
    vec3 originInvDir;
};

// Robust slab bound (Ize 2013, "Robust BVH Ray Traversal"): the far distance is scaled up by
// 1 + 2·gamma(3) so rounding in the slab arithmetic never culls a box the ray touches.
const float ES_SLAB_FAR_SCALE = 1.0000003576f;
// Components of `dir` closer to zero than this are replaced by ±this, so 1/dir stays finite.
const float ES_MIN_DIR_COMPONENT = 1e-20f;

EsRay es_makeRay(vec3 origin, vec3 dir) {
    vec3 safeDir = dir;
    for (int axis = 0; axis < 3; ++axis) {
        if (abs(safeDir[axis]) < ES_MIN_DIR_COMPONENT) {
            safeDir[axis] = (safeDir[axis] < 0.0f) ? -ES_MIN_DIR_COMPONENT : ES_MIN_DIR_COMPONENT;
        }
    }
    vec3 invDir = 1.0f / safeDir;
    return EsRay(origin, dir, invDir, origin * invDir);
}

// Entry and exit distance of the ray through box [bmin, bmax] clipped to [tMin, tMax]; the box is
// hit when x <= y.
vec2 es_slab(EsRay ray, vec3 bmin, vec3 bmax, float tMin, float tMax) {
    vec3 t0 = fma(bmin, ray.invDir, -ray.originInvDir);
    vec3 t1 = fma(bmax, ray.invDir, -ray.originInvDir);
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), max(tNear.z, tMin));
    float leave = min(min(tFar.x, tFar.y), min(tFar.z, tMax)) * ES_SLAB_FAR_SCALE;
    return vec2(enter, leave);
}

// Möller & Trumbore 1997 ray–triangle test, two-sided. Returns (t, u, v); t is +inf on a miss
// (parallel ray, outside the triangle) so the caller's range test rejects it.
vec3 es_intersectTriangle(EsRay ray, vec3 v0, vec3 v1, vec3 v2) {
    vec3 e1 = v1 - v0;
    vec3 e2 = v2 - v0;
    vec3 p = cross(ray.dir, e2);
    float det = dot(e1, p);
    vec3 s = ray.origin - v0;
    vec3 q = cross(s, e1);
    float invDet = 1.0f / det;
    float u = dot(s, p) * invDet;
    float v = dot(ray.dir, q) * invDet;
    float t = dot(e2, q) * invDet;
    bool inside = det != 0.0f && u >= 0.0f && v >= 0.0f && u + v <= 1.0f;
    return vec3(inside ? t : uintBitsToFloat(0x7F800000u), u, v);
}

// The triangle range [first, first + count) clipped to the triangles actually bound.
uvec2 es_leafRange(uint first, uint count, uint triCount) {
    uint begin = min(first, triCount);
    return uvec2(begin, begin + min(count, triCount - begin));
}

EsHit es_traceClosestRange(vec3 origin, vec3 dir, float tMin, float tMax) {
    EsHit best = EsHit(tMax, ES_INVALID_INDEX, 0.0f, 0.0f, false);
    uint nodeCount = uint(es_nodes.length());
    uint triCount = uint(es_triVerts.length());
    if (nodeCount == 0u || !(tMin < tMax)) return best;
    EsRay ray = es_makeRay(origin, dir);

    // Stack of nodes still to visit with the distance at which the ray enters them, so a node
    // behind the closest hit found since it was pushed is dropped when popped.
    uint stackNode[ES_BVH_STACK_SIZE];
    float stackEnter[ES_BVH_STACK_SIZE];
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u;
    while (work < ES_BVH_MAX_ITERATIONS) {
        work += 1u;
        BvhNode n = es_nodes[node];
        vec2 left = es_slab(ray, n.leftMin, n.leftMax, tMin, best.t);
        vec2 right = es_slab(ray, n.rightMin, n.rightMax, tMin, best.t);
        bool enterLeft = left.x <= left.y;
        bool enterRight = right.x <= right.y;

        // Leaf children: test their triangles now (the boxes were just tested).
        for (int side = 0; side < 2; ++side) {
            bool isLeft = side == 0;
            uint count = isLeft ? n.leftCount : n.rightCount;
            if (count == 0u || !(isLeft ? enterLeft : enterRight)) continue;
            uvec2 range = es_leafRange(isLeft ? n.left : n.right, count, triCount);
            work += range.y - range.x;
            for (uint i = range.x; i < range.y; ++i) {
                TriVerts tri = es_triVerts[i];
                vec3 tuv = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
                if (tuv.x > tMin && tuv.x < best.t) {
                    best = EsHit(tuv.x, i, tuv.y, tuv.z, true);
                }
            }
        }

        // Interior children: descend into the nearer, push the farther.
        enterLeft = enterLeft && n.leftCount == 0u && n.left < nodeCount && left.x <= best.t;
        enterRight = enterRight && n.rightCount == 0u && n.right < nodeCount && right.x <= best.t;
        if (enterLeft && enterRight) {
            bool leftFirst = left.x <= right.x;
            node = leftFirst ? n.left : n.right;
            if (stackSize < ES_BVH_STACK_SIZE) {
                stackNode[stackSize] = leftFirst ? n.right : n.left;
                stackEnter[stackSize] = leftFirst ? right.x : left.x;
                stackSize += 1;
            }
            continue;
        }
        if (enterLeft || enterRight) {
            node = enterLeft ? n.left : n.right;
            continue;
        }

        // Neither: pop the next node the ray can still reach in front of the closest hit.
        bool popped = false;
        while (stackSize > 0) {
            stackSize -= 1;
            if (stackEnter[stackSize] <= best.t) {
                node = stackNode[stackSize];
                popped = true;
                break;
            }
        }
        if (!popped) break;
    }
    return best;
}

EsHit es_traceClosest(vec3 origin, vec3 dir, float tMax) {
    return es_traceClosestRange(origin, dir, 0.0f, tMax);
}

bool es_traceAnyRange(vec3 origin, vec3 dir, float tMin, float tMax) {
    uint nodeCount = uint(es_nodes.length());
    uint triCount = uint(es_triVerts.length());
    if (nodeCount == 0u || !(tMin < tMax)) return false;
    EsRay ray = es_makeRay(origin, dir);

    uint stackNode[ES_BVH_STACK_SIZE];
    int stackSize = 0;
    uint node = 0u;
    uint work = 0u;
    while (work < ES_BVH_MAX_ITERATIONS) {
        work += 1u;
        BvhNode n = es_nodes[node];
        vec2 left = es_slab(ray, n.leftMin, n.leftMax, tMin, tMax);
        vec2 right = es_slab(ray, n.rightMin, n.rightMax, tMin, tMax);
        bool enterLeft = left.x <= left.y;
        bool enterRight = right.x <= right.y;

        for (int side = 0; side < 2; ++side) {
            bool isLeft = side == 0;
            uint count = isLeft ? n.leftCount : n.rightCount;
            if (count == 0u || !(isLeft ? enterLeft : enterRight)) continue;
            uvec2 range = es_leafRange(isLeft ? n.left : n.right, count, triCount);
            work += range.y - range.x;
            for (uint i = range.x; i < range.y; ++i) {
                TriVerts tri = es_triVerts[i];
                float t = es_intersectTriangle(ray, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz).x;
                if (t > tMin && t < tMax) return true;
            }
        }

        enterLeft = enterLeft && n.leftCount == 0u && n.left < nodeCount;
        enterRight = enterRight && n.rightCount == 0u && n.right < nodeCount;
        if (enterLeft && enterRight) {
            node = n.left;
            if (stackSize < ES_BVH_STACK_SIZE) {
                stackNode[stackSize] = n.right;
                stackSize += 1;
            }
            continue;
        }
        if (enterLeft || enterRight) {
            node = enterLeft ? n.left : n.right;
            continue;
        }
        if (stackSize == 0) break;
        stackSize -= 1;
        node = stackNode[stackSize];
    }
    return false;
}

bool es_traceAny(vec3 origin, vec3 dir, float tMax) {
    return es_traceAnyRange(origin, dir, 0.0f, tMax);
}

#endif
