// The GPU traversal (glsl/bvh_traverse.glsl through glsl/raycast.comp) against two independent
// references on the same scenes and rays: the CPU traversal of the same flat arrays
// (bvh/traverse.h, watertight triangle test) and Embree 3 (its own BVH over the same triangles).
// docs/design.md ("Hits agree with Embree"): hits agree when the primitive is the same, or |Δt| ≤ 1e-4·t, or the two triangles
// share an edge; hit/miss disagreements on at most 1 ray in 10⁵. Plus bounded traversal on
// corrupt data and the upload's refusals.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/gpu_scene.h"
#include "bench/embree_reference.h"
#include "bench/hit_agreement.h"
#include "bvh/four_wide.h"
#include "bvh/traverse.h"
#include "core/error.h"
#include "gl/gl_test_util.h"
#include "bench/bench_scenes.h"
#include "render/gpu_scene_buffers.h"
#include "bench/ray_caster.h"
#include "bench/ray_sets.h"
#include "scene/builtin.h"

namespace eyesim::bench {
namespace {

using render::buildGpuScene;
using render::GpuScene;
using render::GpuSceneBuffers;

// 10⁵ rays per scene, so the hit/miss allowance of docs/design.md ("Hits agree with Embree") is one ray.
constexpr std::size_t kRaysPerScene = 100'000;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

bvh::Ray toCpuRay(const gpu::Ray& r) {
    return bvh::Ray{r.origin, r.direction, r.tMin, r.tMax};
}

std::vector<bvh::Ray> toCpuRays(const std::vector<gpu::Ray>& rays) {
    std::vector<bvh::Ray> out;
    out.reserve(rays.size());
    for (const gpu::Ray& r : rays) out.push_back(toCpuRay(r));
    return out;
}

std::vector<bvh::Hit> toCpuHits(const std::vector<gpu::RayHit>& hits) {
    std::vector<bvh::Hit> out;
    out.reserve(hits.size());
    for (const gpu::RayHit& h : hits) {
        const bool hit = h.triangle != ES_INVALID_INDEX;
        out.push_back(bvh::Hit{h.t, h.triangle, h.u, h.v, hit});
    }
    return out;
}

std::string describe(const bench::HitComparison& c, const std::vector<gpu::Ray>& rays) {
    std::string text = bench::summarise(c);
    for (const std::string& line : bench::describeDisagreements(c, toCpuRays(rays), "GPU", "reference")) text += "\n  " + line;
    return text;
}

struct SceneCase {
    const char* name;
    scene::Scene (*make)();
};

scene::Scene benchScene10k() { return makeBenchScene(10'000, 7); }
scene::Scene cornellBox() { return scene::makeBuiltinScene("cornell-box"); }
scene::Scene street() { return scene::makeBuiltinScene("street"); }

class RaycastAgreement : public ::testing::TestWithParam<SceneCase> {
protected:
    void SetUp() override { test::glContext(); }
};

TEST_P(RaycastAgreement, GpuClosestHitsAgreeWithCpuTraversalAndEmbree) {
    const render::GpuScene scene = render::buildGpuScene(GetParam().make());
    ASSERT_GT(scene.bvh.triVerts.size(), 10u);
    const std::vector<gpu::Ray> rays = makeRandomRays(scene.bvh, kRaysPerScene, 12345u);
    const std::vector<bvh::Ray> cpuRays = toCpuRays(rays);

    const GpuSceneBuffers buffers(scene, GetParam().name);
    RayCaster caster;
    const std::vector<bvh::Hit> gpu = toCpuHits(caster.castClosest(buffers, rays));

    std::vector<bvh::Hit> cpu;
    cpu.reserve(rays.size());
    for (const bvh::Ray& r : cpuRays) cpu.push_back(bvh::intersectClosest(scene.bvh, r));
    const bench::EmbreeReference embree(scene.bvh);
    const std::vector<bvh::Hit> reference = embree.intersect(cpuRays, bench::EmbreeMode::Single, 2);

    // The rays must test something: most of the aimed half hits, some of the random half misses.
    std::size_t hits = 0;
    for (const bvh::Hit& h : reference) hits += h.hit ? 1u : 0u;
    EXPECT_GT(hits, rays.size() / 2) << "too few rays hit for the comparison to mean anything";
    EXPECT_LT(hits, rays.size()) << "no ray missed";

    const bench::HitComparison vsCpu = bench::compareHitSets(scene.bvh, gpu, cpu);
    EXPECT_TRUE(vsCpu.withinSpec()) << "GPU vs CPU traversal: " << describe(vsCpu, rays);
    const bench::HitComparison vsEmbree = bench::compareHitSets(scene.bvh, gpu, reference);
    EXPECT_TRUE(vsEmbree.withinSpec()) << "GPU vs Embree: " << describe(vsEmbree, rays);

    // Barycentrics reproduce the hit point on the hit triangle (t and u, v are consistent).
    std::size_t checked = 0;
    for (std::size_t i = 0; i < rays.size() && checked < 2000; ++i) {
        if (!gpu[i].hit) continue;
        const gpu::TriVerts& tri = scene.bvh.triVerts[gpu[i].triangle];
        const glm::vec3 onTriangle = glm::vec3(tri.v0) * (1.0f - gpu[i].u - gpu[i].v) + glm::vec3(tri.v1) * gpu[i].u +
                                     glm::vec3(tri.v2) * gpu[i].v;
        const glm::vec3 onRay = rays[i].origin + gpu[i].t * rays[i].direction;
        EXPECT_LT(glm::length(onTriangle - onRay), 1e-4f * std::max(1.0f, gpu[i].t)) << "ray " << i;
        EXPECT_GE(gpu[i].u, 0.0f);
        EXPECT_GE(gpu[i].v, 0.0f);
        EXPECT_LE(gpu[i].u + gpu[i].v, 1.0f + 1e-6f);
        ++checked;
    }
    EXPECT_GT(checked, 1000u);
}

TEST_P(RaycastAgreement, GpuAnyHitAgreesWithEmbreeOcclusion) {
    const render::GpuScene scene = render::buildGpuScene(GetParam().make());
    std::vector<gpu::Ray> rays = makeRandomRays(scene.bvh, kRaysPerScene / 4, 999u);
    const bench::EmbreeReference embree(scene.bvh);
    // Shadow-ray segments: each ends at a random fraction (0.2–1.8) of its closest hit's
    // distance, so about half are occluded and half stop short of the first surface.
    std::mt19937 rng(4242u);
    std::uniform_real_distribution<float> fraction(0.2f, 1.8f);
    for (gpu::Ray& r : rays) {
        const bvh::Hit first = embree.intersect1(toCpuRay(r));
        if (first.hit) r.tMax = first.t * fraction(rng);
    }
    const std::vector<bvh::Ray> cpuRays = toCpuRays(rays);

    const GpuSceneBuffers buffers(scene, GetParam().name);
    RayCaster caster;
    const std::vector<bool> gpu = caster.castAny(buffers, rays);

    std::size_t occluded = 0;
    std::size_t disagreeEmbree = 0;
    std::size_t disagreeCpu = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const bool reference = embree.occluded1(cpuRays[i]);
        occluded += reference ? 1u : 0u;
        if (gpu[i] != reference) ++disagreeEmbree;
        if (gpu[i] != bvh::intersectAny(scene.bvh, cpuRays[i])) ++disagreeCpu;
    }
    EXPECT_GT(occluded, rays.size() / 5);
    EXPECT_LT(occluded, rays.size() * 4 / 5);
    // A segment that ends within rounding of a surface may go either way: allow 1 in 10⁴.
    EXPECT_LE(disagreeEmbree, rays.size() / 10'000) << disagreeEmbree << " of " << rays.size();
    EXPECT_LE(disagreeCpu, rays.size() / 10'000) << disagreeCpu << " of " << rays.size();
}

TEST_P(RaycastAgreement, LensRayBundlesAgreeWithEmbree) {
    // The rays a render casts: 48×48 pixels × 17 pupil samples converging at 2 m, from the
    // scene's eye.
    const scene::Scene source = GetParam().make();
    const render::GpuScene scene = render::buildGpuScene(source);
    const std::vector<gpu::Ray> rays = eyeToWorld(makeLensRays({48, 48, 40.0}, {}), source.eye);
    const std::vector<bvh::Ray> cpuRays = toCpuRays(rays);
    const GpuSceneBuffers buffers(scene, GetParam().name);
    // Narrow workgroups and several dispatches: the per-chunk buffer ranges must add up.
    RayCasterSettings narrow;
    narrow.localSize = 16;
    narrow.raysPerDispatch = 4096;
    RayCaster caster(narrow);
    const std::vector<bvh::Hit> gpu = toCpuHits(caster.castClosest(buffers, rays));
    const bench::EmbreeReference embree(scene.bvh);
    const std::vector<bvh::Hit> reference = embree.intersect(cpuRays, bench::EmbreeMode::Packet16Coherent, 2);
    std::size_t hits = 0;
    for (const bvh::Hit& h : reference) hits += h.hit ? 1u : 0u;
    EXPECT_GT(hits, rays.size() / 2) << "the eye sees too little of the scene";
    const bench::HitComparison c = bench::compareHitSets(scene.bvh, gpu, reference);
    EXPECT_EQ(c.differ, 0u) << describe(c, rays);
    EXPECT_LE(c.allowed(), 1u) << describe(c, rays);
}

// The coherent bundle traversal (ES_RAYCAST_BUNDLES: a subgroup's rays share node visits, decided
// by votes) is not the default here, but it is kept for GPUs: its closest and any hits must
// agree with Embree as the single-ray path's do, including with lanes that finish early.
TEST_P(RaycastAgreement, BundleTraversalAgreesWithEmbree) {
    const scene::Scene source = GetParam().make();
    const render::GpuScene scene = render::buildGpuScene(source);
    const std::vector<gpu::Ray> rays = eyeToWorld(makeLensRays({32, 32, 40.0}, {}), source.eye);
    const std::vector<bvh::Ray> cpuRays = toCpuRays(rays);
    const GpuSceneBuffers buffers(scene, GetParam().name);
    RayCasterSettings bundles;
    bundles.defines = {{"ES_RAYCAST_BUNDLES", "1"}};
    RayCaster caster(bundles);
    const bench::EmbreeReference embree(scene.bvh);
    const std::vector<bvh::Hit> gpu = toCpuHits(caster.castClosest(buffers, rays));
    const std::vector<bvh::Hit> reference = embree.intersect(cpuRays, bench::EmbreeMode::Single, 2);
    const bench::HitComparison c = bench::compareHitSets(scene.bvh, gpu, reference);
    EXPECT_EQ(c.differ, 0u) << describe(c, rays);
    EXPECT_LE(c.allowed(), 1u) << describe(c, rays);

    // Any hit on segments that end halfway to the closest hit or past it: half are occluded.
    std::vector<gpu::Ray> segments = rays;
    for (std::size_t i = 0; i < segments.size(); ++i)
        segments[i].tMax = reference[i].hit ? reference[i].t * ((i % 2 == 0) ? 0.5f : 1.5f) : 100.0f;
    const std::vector<bool> any = caster.castAny(buffers, segments);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const bool occluded = any[i];
        const bool expected = reference[i].hit && i % 2 == 1;
        wrong += (occluded != expected) ? 1u : 0u;
    }
    EXPECT_LE(wrong, segments.size() / 10'000) << wrong << " of " << segments.size();
}

INSTANTIATE_TEST_SUITE_P(Scenes, RaycastAgreement,
                         ::testing::Values(SceneCase{"bench-10k", &benchScene10k}, SceneCase{"cornell-box", &cornellBox},
                                           SceneCase{"street", &street}),
                         [](const ::testing::TestParamInfo<SceneCase>& param) {
                             std::string name = param.param.name;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

// The slab test must be conservative everywhere, not only near the world origin (Ize 2013): a
// 20 m triangle 400 km out, and rays from just above it whose exact crossing (in double precision)
// lies inside it, at least 2e-4 of its size from every edge (no grazing). The form
// fma(b, 1/d, −o/d) rounds o/d on its own and loses about ε·|o| ≈ 2.4 cm of position there, so it
// culled the triangle's box for 2–3 % of these rays; (b − o)·(1/d) widened by 1 + 2γ(3) misses none.
TEST(RaycastRobustness, BoxTestIsConservativeFarFromTheOrigin) {
    test::glContext();
    const float x0 = 4.0e5f;
    const float side = 20.0f;
    scene::Scene source;
    source.name = "far-triangle";
    source.materials.push_back(scene::Material{.name = "grey"});
    scene::Mesh mesh;
    mesh.positions = {{x0, 0.0f, 0.0f}, {x0 + side, 0.0f, 0.0f}, {x0, side, 0.0f}};
    mesh.indices = {0, 1, 2};
    mesh.material = 0;
    source.meshes.push_back(mesh);
    const GpuScene scene = buildGpuScene(source);

    std::mt19937 rng(5u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<gpu::Ray> rays;
    std::vector<double> expectedT;
    while (rays.size() < 8192) {
        const glm::vec3 o(x0 + 0.2f * (unit(rng) - 0.5f), side * (0.2f + 0.6f * unit(rng)), 0.5f + 2.0f * unit(rng));
        const glm::vec3 d(0.02f * (unit(rng) - 0.5f), unit(rng) - 0.5f, -1.0f);
        const double t = -static_cast<double>(o.z) / d.z;
        const double b1 = (o.x + t * d.x - static_cast<double>(x0)) / side;
        const double b2 = (o.y + t * d.y) / side;
        if (std::min({b1, b2, 1.0 - b1 - b2}) < 2e-4) continue;
        rays.push_back({o, 0.0f, d, kInfinity});
        expectedT.push_back(t);
    }
    const GpuSceneBuffers buffers(scene, source.name);
    RayCaster caster;
    const std::vector<gpu::RayHit> hits = caster.castClosest(buffers, rays);
    std::size_t missed = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        if (hits[i].triangle != 0u) {
            if (++missed <= 5)
                ADD_FAILURE() << "ray " << i << " origin (" << rays[i].origin.x << ", " << rays[i].origin.y << ", "
                              << rays[i].origin.z << ") direction (" << rays[i].direction.x << ", " << rays[i].direction.y
                              << ", " << rays[i].direction.z << ") misses the triangle it crosses at t = " << expectedT[i];
            continue;
        }
        EXPECT_NEAR(hits[i].t, expectedT[i], 1e-4 * expectedT[i]) << "ray " << i;
    }
    EXPECT_EQ(missed, 0u) << "of " << rays.size() << " rays";
}

// Hand-made, unvalidated buffers bound directly: traversal must end (fixed stack, iteration cap,
// index checks) and report a miss where the data leads nowhere.
class RaycastCorruptData : public ::testing::Test {
protected:
    void SetUp() override {
        test::glContext();
        caster_ = std::make_unique<RayCaster>();
    }

    static gpu::BvhNode interior(std::uint32_t left, std::uint32_t right) {
        const glm::vec3 lo(-10.0f);
        const glm::vec3 hi(10.0f);
        return gpu::BvhNode{lo, left, hi, 0u, lo, right, hi, 0u};
    }
    static bvh::WideChild wideInterior(std::uint32_t node) {
        return bvh::WideChild{glm::vec3(-10.0f), node, glm::vec3(10.0f), 0u};
    }
    static bvh::WideChild wideLeaf(std::uint32_t first, std::uint32_t count) {
        return bvh::WideChild{glm::vec3(-10.0f), first, glm::vec3(10.0f), count};
    }
    static bvh::WideChild wideAbsent() {
        return bvh::WideChild{glm::vec3(1.0f), ES_INVALID_INDEX, glm::vec3(-1.0f), 0u};
    }
    // Four children per node, quantised as the scene build does (no validation: the point is bad
    // indices).
    static std::vector<gpu::BvhQuantNode> quantised(const std::vector<bvh::WideChild>& children) {
        return bvh::quantiseFourWide(children);
    }
    // Casts through `wide` (four-wide nodes, the default traversal) when given, else `nodes`
    // (two-wide, ES_BVH_TWO_WIDE).
    std::vector<gpu::RayHit> cast(const std::vector<gpu::BvhNode>& nodes, const std::vector<gpu::TriVerts>& tris,
                                  const std::vector<gpu::BvhQuantNode>& wide = {}) {
        if (wide.empty()) {
            RayCasterSettings twoWide;
            twoWide.defines = {{"ES_BVH_TWO_WIDE", "1"}};
            caster_ = std::make_unique<RayCaster>(twoWide);
        }
        wide_ = gl::makeBuffer(std::max<std::size_t>(wide.size(), 1) * sizeof(gpu::BvhQuantNode), wide.empty() ? nullptr : wide.data(), 0);
        wideTexels_ = gl::makeTexture(GL_TEXTURE_BUFFER);
        glTextureBuffer(wideTexels_.id(), GL_RGBA32UI, wide_.id());
        glBindTextureUnit(ES_TEXTURE_UNIT_BVH_WIDE_NODES, wideTexels_.id());
        nodes_ = gl::makeBuffer(nodes.size() * sizeof(gpu::BvhNode), nodes.data(), 0);
        tris_ = gl::makeBuffer(tris.size() * sizeof(gpu::TriVerts), tris.empty() ? nullptr : tris.data(), 0);
        // Traversal fetches through RGBA32F buffer-texture views of the two buffers.
        nodeTexels_ = gl::makeTexture(GL_TEXTURE_BUFFER);
        glTextureBuffer(nodeTexels_.id(), GL_RGBA32F, nodes_.id());
        triTexels_ = gl::makeTexture(GL_TEXTURE_BUFFER);
        glTextureBuffer(triTexels_.id(), GL_RGBA32F, tris_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_BVH_NODES, nodes_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_TRI_VERTS, tris_.id());
        glBindTextureUnit(ES_TEXTURE_UNIT_BVH_NODES, nodeTexels_.id());
        glBindTextureUnit(ES_TEXTURE_UNIT_TRI_VERTS, triTexels_.id());
        const std::vector<gpu::Ray> rays = {
            {glm::vec3(-0.3f, -0.3f, 5.0f), 0.0f, glm::vec3(0.0f, 0.0f, -1.0f), kInfinity},
            {glm::vec3(-0.5f, -0.6f, 5.0f), 0.0f, glm::vec3(0.0f, 0.05f, -1.0f), kInfinity},
        };
        caster_->setRays(rays);
        seconds_ = caster_->castOnBoundScene(RayQuery::Closest);
        return caster_->hits();
    }
    std::unique_ptr<RayCaster> caster_;
    gl::Buffer nodes_;
    gl::Buffer tris_;
    gl::Buffer wide_;
    gl::Texture wideTexels_;
    gl::Texture nodeTexels_;
    gl::Texture triTexels_;
    double seconds_ = 0.0;
};

TEST_F(RaycastCorruptData, SelfReferencingNodesEndAtTheIterationCap) {
    // Node 0's children are node 0: an endless tree. The stack fills and the cap ends it.
    const std::vector<gpu::RayHit> hits = cast({interior(0u, 0u)}, {});
    for (const gpu::RayHit& h : hits) EXPECT_EQ(h.triangle, ES_INVALID_INDEX);
    EXPECT_LT(seconds_, 60.0);
}

TEST_F(RaycastCorruptData, SelfReferencingWideNodesEndAtTheIterationCap) {
    const std::vector<gpu::RayHit> hits =
        cast({interior(0u, 0u)}, {}, quantised({wideInterior(0u), wideInterior(0u), wideInterior(0u), wideInterior(0u)}));
    for (const gpu::RayHit& h : hits) EXPECT_EQ(h.triangle, ES_INVALID_INDEX);
    EXPECT_LT(seconds_, 60.0);
}

TEST_F(RaycastCorruptData, GarbageWideNodesNeverReadOutsideTheBuffersOrHang) {
    // Random bytes for every field of 64 quantised nodes — exponents that make a scale 0, infinite
    // or NaN, indices anywhere, counts up to 255 — over the one real triangle. Every hit must be
    // that triangle, and the cast must end (the iteration cap).
    const gpu::TriVerts quadHalf{glm::vec4(-1, -1, 0, 1), glm::vec4(1, -1, 0, 1), glm::vec4(-1, 1, 0, 1)};
    std::mt19937 rng(12);
    std::vector<gpu::BvhQuantNode> wide(64);
    for (gpu::BvhQuantNode& n : wide) {
        auto* words = reinterpret_cast<std::uint32_t*>(&n);
        for (std::size_t w = 0; w < sizeof(n) / 4; ++w) words[w] = static_cast<std::uint32_t>(rng());
        for (int c = 0; c < ES_BVH_WIDTH; ++c) n.index[c] %= 80u; // some inside the 64 nodes, some past them
    }
    const std::vector<gpu::RayHit> hits = cast({interior(0u, 0u)}, {quadHalf}, wide);
    for (const gpu::RayHit& h : hits) EXPECT_TRUE(h.triangle == ES_INVALID_INDEX || h.triangle == 0u) << h.triangle;
    EXPECT_LT(seconds_, 60.0);
}

TEST_F(RaycastCorruptData, OutOfRangeWideIndicesAreSkipped) {
    // As below, in four-wide nodes: a child past the node array, a leaf past the triangles, a
    // leaf overhanging the end (255 triangles, clipped to the one there is), an absent slot.
    const gpu::TriVerts quadHalf{glm::vec4(-1, -1, 0, 1), glm::vec4(1, -1, 0, 1), glm::vec4(-1, 1, 0, 1)};
    const std::vector<gpu::RayHit> hits =
        cast({interior(0u, 0u)}, {quadHalf},
             quantised({wideInterior(1u), wideInterior(7u), wideAbsent(), wideAbsent(), wideLeaf(1000u, 5u),
                        wideLeaf(0u, 255u), wideInterior(1000u), wideAbsent()}));
    EXPECT_EQ(hits[0].triangle, 0u);
    EXPECT_NEAR(hits[0].t, 5.0f, 1e-5f);
    EXPECT_EQ(hits[1].triangle, 0u);
}

TEST_F(RaycastCorruptData, OutOfRangeIndicesAreSkipped) {
    // Children past the node array, a leaf whose triangles lie past the triangle array, and a
    // leaf that overhangs the end: only the one real triangle can be hit.
    const gpu::TriVerts quadHalf{glm::vec4(-1, -1, 0, 1), glm::vec4(1, -1, 0, 1), glm::vec4(-1, 1, 0, 1)};
    std::vector<gpu::BvhNode> nodes = {interior(1u, 7u), interior(1000u, 0u)};
    nodes[1].leftCount = 5u;   // leaf of triangles 1000..1004: none exist
    nodes[1].right = 0u;       // leaf 0..0xFFFFFFFF: clipped to the single triangle
    nodes[1].rightCount = 0xFFFFFFFFu;
    const std::vector<gpu::RayHit> hits = cast(nodes, {quadHalf});
    EXPECT_EQ(hits[0].triangle, 0u);
    EXPECT_NEAR(hits[0].t, 5.0f, 1e-5f);
    EXPECT_EQ(hits[1].triangle, 0u);
}

TEST(GpuSceneBuffersLimits, RefusesBuffersOverTheBudgetNamingTheBuffer) {
    test::glContext();
    const render::GpuScene scene = render::buildGpuScene(makeBenchScene(2'000, 3));
    // A budget one byte short of the vertex buffer (the first buffer, in binding order, that is
    // larger than the BVH nodes) must refuse it, by name, with its size and the limit.
    const std::size_t vertexBytes = scene.bvh.triVerts.size() * sizeof(gpu::TriVerts);
    ASSERT_LT(scene.bvh.nodes.size() * sizeof(gpu::BvhNode), vertexBytes - 1);
    try {
        const GpuSceneBuffers buffers(scene, "bench-2k", static_cast<long long>(vertexBytes - 1));
        FAIL() << "a scene over the buffer budget was uploaded";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("bench-2k"), std::string::npos) << message;
        EXPECT_NE(message.find("tri_verts"), std::string::npos) << message;
        EXPECT_NE(message.find(std::to_string(vertexBytes)), std::string::npos) << message;
        EXPECT_NE(message.find(std::to_string(vertexBytes - 1)), std::string::npos) << message;
    }
    const GpuSceneBuffers fits(scene, "bench-2k");
    EXPECT_EQ(fits.triangleCount(), scene.bvh.triVerts.size());
}

TEST(GpuSceneBuffersLimits, RefusesInvalidScenesBeforeUpload) {
    test::glContext();
    render::GpuScene scene = render::buildGpuScene(makeBenchScene(2'000, 3));
    scene.bvh.nodes[0].left = static_cast<std::uint32_t>(scene.bvh.nodes.size() + 10);
    scene.bvh.nodes[0].leftCount = 0;
    EXPECT_THROW(GpuSceneBuffers(scene, "corrupt"), InputError);
}

} // namespace
} // namespace eyesim::bench
