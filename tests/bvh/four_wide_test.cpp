// The four-wide collapse (engine/bvh/four_wide.h): the same leaves and boxes as the two-wide
// tree, fewer nodes, and a stack the GPU traversal can hold; quantised boxes that contain the
// float boxes within one grid step; validation of hand-broken nodes.
#include "bvh/four_wide.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/gpu_scene.h"
#include "test_scenes.h"

namespace eyesim::bvh {
namespace {

using Range = std::pair<std::uint32_t, std::uint32_t>; // first triangle, count

std::map<Range, std::pair<glm::vec3, glm::vec3>> binaryLeaves(const std::vector<gpu::BvhNode>& nodes) {
    std::map<Range, std::pair<glm::vec3, glm::vec3>> leaves;
    for (const gpu::BvhNode& n : nodes) {
        if (n.leftCount > 0) leaves[{n.left, n.leftCount}] = {n.leftMin, n.leftMax};
        if (n.rightCount > 0) leaves[{n.right, n.rightCount}] = {n.rightMin, n.rightMax};
    }
    return leaves;
}

bool contains(const WideChild& outer, const WideChild& inner) {
    return glm::all(glm::lessThanEqual(outer.min, inner.min)) && glm::all(glm::greaterThanEqual(outer.max, inner.max));
}

TEST(FourWide, SameLeavesAndBoxesInHalfTheNodes) {
    const render::GpuScene scene = render::buildGpuScene(test::sceneWithMeshes({test::triangleSoup(5000, 0.05f, 11)}));
    const std::vector<WideChild> wide = collapseToFourWide(scene.bvh.nodes);
    const std::vector<gpu::BvhQuantNode> quantised = quantiseFourWide(wide);
    ASSERT_EQ(scene.wideNodes.size(), quantised.size());
    ASSERT_EQ(std::memcmp(scene.wideNodes.data(), quantised.data(), quantised.size() * sizeof(gpu::BvhQuantNode)), 0)
        << "buildGpuScene uploads this collapse, quantised, and both steps are deterministic";
    ASSERT_EQ(wide.size() % ES_BVH_WIDTH, 0u);
    const std::size_t wideCount = wide.size() / ES_BVH_WIDTH;
    // Every leaf of the binary tree exactly once, with its box; every triangle in one leaf.
    std::map<Range, std::pair<glm::vec3, glm::vec3>> expected = binaryLeaves(scene.bvh.nodes);
    std::vector<int> covered(scene.bvh.triVerts.size(), 0);
    std::vector<int> parents(wideCount, 0);
    std::size_t children = 0;
    for (std::size_t n = 0; n < wideCount; ++n) {
        for (std::size_t k = 0; k < ES_BVH_WIDTH; ++k) {
            const WideChild& c = wide[n * ES_BVH_WIDTH + k];
            if (c.count > 0) {
                ++children;
                const auto it = expected.find({c.index, c.count});
                ASSERT_NE(it, expected.end()) << "wide leaf " << c.index << " + " << c.count << " is no binary leaf";
                EXPECT_EQ(c.min, it->second.first);
                EXPECT_EQ(c.max, it->second.second);
                expected.erase(it);
                for (std::uint32_t t = c.index; t < c.index + c.count; ++t) ++covered[t];
            } else if (c.index != ES_INVALID_INDEX) {
                ++children;
                ASSERT_GT(c.index, n);
                ASSERT_LT(c.index, wideCount);
                ++parents[c.index];
                // An interior child's box holds every box of the node it names.
                for (std::size_t j = 0; j < ES_BVH_WIDTH; ++j) {
                    const WideChild& g = wide[c.index * ES_BVH_WIDTH + j];
                    if (g.count > 0 || g.index != ES_INVALID_INDEX) {
                        EXPECT_TRUE(contains(c, g)) << "node " << c.index;
                    }
                }
            } else {
                EXPECT_TRUE(glm::any(glm::greaterThan(c.min, c.max))) << "an absent slot's box must be empty";
            }
        }
    }
    EXPECT_TRUE(expected.empty()) << expected.size() << " binary leaves are missing";
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    EXPECT_EQ(parents[0], 0);
    for (std::size_t n = 1; n < wideCount; ++n) EXPECT_EQ(parents[n], 1) << "wide node " << n;
    // The greedy fill: a node with fewer than four children has only leaves (nothing left to
    // merge), and so the wide tree has fewer nodes than the binary one.
    for (std::size_t n = 0; n < wideCount; ++n) {
        int present = 0;
        int interior = 0;
        for (std::size_t k = 0; k < ES_BVH_WIDTH; ++k) {
            const WideChild& c = wide[n * ES_BVH_WIDTH + k];
            present += (c.count > 0 || c.index != ES_INVALID_INDEX) ? 1 : 0;
            interior += (c.count == 0 && c.index != ES_INVALID_INDEX) ? 1 : 0;
        }
        if (present < 4) {
            EXPECT_EQ(interior, 0) << "wide node " << n << " could have merged a child";
        }
    }
    EXPECT_LT(wideCount, scene.bvh.nodes.size());
    std::printf("%zu binary nodes -> %zu wide nodes, %.2f children each\n", scene.bvh.nodes.size(), wideCount,
                static_cast<double>(children) / static_cast<double>(wideCount));
    EXPECT_NO_THROW(validateFourWide(wide, scene.bvh.triVerts.size()));
}

// A spine 60 nodes deep (its deepest leaf at depth 62: inside the binary traversal's stack)
// whose every node also holds a three-level subtree with larger boxes: collapsed greedily, each
// wide node would take one spine step and three subtree nodes, four interior children, and push
// three entries per spine step — 180 in all, past the GPU's 64-entry stack — so the collapse keeps
// this tree two-wide (one wide node per binary node).
TEST(FourWide, ATreeThatWouldOverflowTheStackStaysTwoWide) {
    std::vector<gpu::BvhNode> nodes;
    std::uint32_t triangle = 0;
    auto box = [](float area) { return std::pair<glm::vec3, glm::vec3>{glm::vec3(0.0f), glm::vec3(std::sqrt(area / 3.0f))}; };
    auto add = [&] { nodes.push_back(gpu::BvhNode{}); return static_cast<std::uint32_t>(nodes.size() - 1); };
    auto setChild = [&](std::uint32_t node, bool left, std::uint32_t index, std::uint32_t count, float area) {
        const auto [lo, hi] = box(area);
        gpu::BvhNode& n = nodes[node];
        (left ? n.leftMin : n.rightMin) = lo;
        (left ? n.leftMax : n.rightMax) = hi;
        (left ? n.left : n.right) = index;
        (left ? n.leftCount : n.rightCount) = count;
    };
    auto twoLeaves = [&] {
        const std::uint32_t n = add();
        setChild(n, true, triangle++, 1, 1.0f);
        setChild(n, false, triangle++, 1, 1.0f);
        return n;
    };
    std::uint32_t spine = add();
    for (int i = 0; i < 60; ++i) {
        const std::uint32_t s = add();
        const std::uint32_t x = twoLeaves();
        const std::uint32_t t = add();
        setChild(s, true, x, 0, 1.0f);
        setChild(s, false, t, 0, 100.0f);
        setChild(t, true, twoLeaves(), 0, 1.0f);
        setChild(t, false, twoLeaves(), 0, 1.0f);
        setChild(spine, false, s, 0, 1000.0f);
        if (i + 1 < 60) {
            const std::uint32_t next = add();
            setChild(spine, true, next, 0, 10.0f);
            spine = next;
        } else {
            setChild(spine, true, triangle++, 1, 1.0f);
        }
    }
    const std::vector<WideChild> wide = collapseToFourWide(nodes);
    EXPECT_NO_THROW(validateFourWide(wide, triangle));
    EXPECT_EQ(wide.size() / ES_BVH_WIDTH, nodes.size()) << "expected one wide node per binary node";
}

TEST(FourWide, ValidationNamesTheBrokenChild) {
    const render::GpuScene scene = render::buildGpuScene(test::sceneWithMeshes({test::triangleSoup(500, 0.05f, 5)}));
    auto expectRefused = [&](std::vector<WideChild> wide, const std::string& part) {
        try {
            validateFourWide(wide, scene.bvh.triVerts.size());
            ADD_FAILURE() << part << ": accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    std::vector<WideChild> wide = collapseToFourWide(scene.bvh.nodes);
    const auto interior = std::find_if(wide.begin(), wide.end(), [](const WideChild& c) { return c.count == 0 && c.index != ES_INVALID_INDEX; });
    const auto leaf = std::find_if(wide.begin(), wide.end(), [](const WideChild& c) { return c.count > 0; });
    ASSERT_NE(interior, wide.end());
    ASSERT_NE(leaf, wide.end());
    const std::size_t i = static_cast<std::size_t>(interior - wide.begin());
    const std::size_t l = static_cast<std::size_t>(leaf - wide.begin());
    const std::string at = "wideNodes[" + std::to_string(i / ES_BVH_WIDTH) + "][" + std::to_string(i % ES_BVH_WIDTH) + "]";
    const std::string atLeaf = "wideNodes[" + std::to_string(l / ES_BVH_WIDTH) + "][" + std::to_string(l % ES_BVH_WIDTH) + "]";

    std::vector<WideChild> loop = wide;
    loop[i].index = static_cast<std::uint32_t>(i / ES_BVH_WIDTH); // itself: a cycle
    expectRefused(loop, at + ".index");
    std::vector<WideChild> past = wide;
    past[i].index = static_cast<std::uint32_t>(wide.size()); // past the nodes
    expectRefused(past, at + ".index");
    std::vector<WideChild> overhang = wide;
    overhang[l].count = static_cast<std::uint32_t>(scene.bvh.triVerts.size());
    expectRefused(overhang, atLeaf + ": triangles");
    std::vector<WideChild> notFinite = wide;
    notFinite[l].max.y = std::numeric_limits<float>::infinity();
    expectRefused(notFinite, atLeaf + ": a box bound is not finite");
    std::vector<WideChild> ragged = wide;
    ragged.pop_back();
    expectRefused(ragged, "not a multiple of 4");

    // The quantised nodes the GPU reads: the same index checks, on the decoded children, and
    // scales that are normal floats.
    auto expectQuantRefused = [&](std::vector<gpu::BvhQuantNode> q, const std::string& part) {
        try {
            validateQuantisedFourWide(q, scene.bvh.triVerts.size());
            ADD_FAILURE() << part << ": accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    const std::vector<gpu::BvhQuantNode> good = quantiseFourWide(wide);
    EXPECT_NO_THROW(validateQuantisedFourWide(good, scene.bvh.triVerts.size()));
    std::vector<gpu::BvhQuantNode> qloop = good;
    qloop[i / ES_BVH_WIDTH].index[static_cast<int>(i % ES_BVH_WIDTH)] = static_cast<std::uint32_t>(i / ES_BVH_WIDTH);
    expectQuantRefused(qloop, at + ".index");
    std::vector<gpu::BvhQuantNode> qpast = good;
    qpast[l / ES_BVH_WIDTH].index[static_cast<int>(l % ES_BVH_WIDTH)] = static_cast<std::uint32_t>(scene.bvh.triVerts.size());
    expectQuantRefused(qpast, atLeaf + ": triangles");
    std::vector<gpu::BvhQuantNode> zeroScale = good;
    zeroScale[1].exponents &= ~0xFF00u; // axis y: exponent byte 0, scale 0
    expectQuantRefused(zeroScale, "wideNodes[1].exponents: byte 1 is 0, outside 1–254");
    std::vector<gpu::BvhQuantNode> nanScale = good;
    nanScale[0].exponents |= 0xFFu; // axis x: exponent byte 255, an infinite scale
    expectQuantRefused(nanScale, "wideNodes[0].exponents: byte 0 is 255");
    std::vector<gpu::BvhQuantNode> nanOrigin = good;
    nanOrigin[0].origin.z = std::numeric_limits<float>::quiet_NaN();
    expectQuantRefused(nanOrigin, "wideNodes[0].origin: a coordinate is not finite");
}

// Every decoded box holds its child's float box and is at most one grid step larger on each
// side, where the grid is 1/255 of the node's box rounded up to a power of two — boxes far from
// the origin, tiny, flat (zero extent) and huge alike; indices and counts pass through.
TEST(FourWide, QuantisedBoxesContainTheFloatBoxesWithinOneStep) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<WideChild> children;
    for (int n = 0; n < 400; ++n) {
        const float offset = (unit(rng) - 0.5f) * std::pow(10.0f, static_cast<float>(n % 6)); // up to 5e4 m from 0
        const float size = std::pow(10.0f, -6.0f + 8.0f * unit(rng));                          // 1 µm … 100 m
        for (int c = 0; c < ES_BVH_WIDTH; ++c) {
            WideChild k{};
            if (c == 3 && n % 3 == 0) { // absent slots
                k.min = glm::vec3(std::numeric_limits<float>::max());
                k.max = glm::vec3(-std::numeric_limits<float>::max());
                k.index = ES_INVALID_INDEX;
                k.count = 0;
                children.push_back(k);
                continue;
            }
            for (int a = 0; a < 3; ++a) {
                const float lo = offset + size * unit(rng);
                const bool flat = (n + c + a) % 7 == 0;
                k.min[a] = lo;
                k.max[a] = flat ? lo : lo + size * unit(rng);
            }
            k.index = static_cast<std::uint32_t>(rng() % 100000);
            k.count = (c + n) % 2 == 0 ? 0u : 1u + static_cast<std::uint32_t>(rng() % 32);
            children.push_back(k);
        }
    }
    // Boxes a hair inside grid planes, where the division rounds onto the plane: a node from −1000
    // to 1000 (grid 8) and a child of ±10 µm, whose minimum − origin rounds up to 1000 in float
    // and maximum − origin down to 1000 — both on plane 125 (0.0), outside the child's box.
    children.push_back(WideChild{glm::vec3(-1000.0f), 0u, glm::vec3(1000.0f), 1u});
    children.push_back(WideChild{glm::vec3(-1e-5f), 1u, glm::vec3(1e-5f), 1u});
    children.push_back(WideChild{glm::vec3(-8.00001f), 2u, glm::vec3(-7.99999f), 1u});
    children.push_back(WideChild{glm::vec3(999.99999f), 3u, glm::vec3(1000.0f), 1u});
    const std::vector<gpu::BvhQuantNode> quantised = quantiseFourWide(children);
    ASSERT_EQ(quantised.size(), children.size() / ES_BVH_WIDTH);
    for (std::size_t n = 0; n < quantised.size(); ++n) {
        glm::vec3 lo(std::numeric_limits<float>::max());
        glm::vec3 hi(-std::numeric_limits<float>::max());
        for (int c = 0; c < ES_BVH_WIDTH; ++c) {
            const WideChild& k = children[n * ES_BVH_WIDTH + static_cast<std::size_t>(c)];
            if (k.index == ES_INVALID_INDEX && k.count == 0) continue;
            lo = glm::min(lo, k.min);
            hi = glm::max(hi, k.max);
        }
        for (int c = 0; c < ES_BVH_WIDTH; ++c) {
            const WideChild& k = children[n * ES_BVH_WIDTH + static_cast<std::size_t>(c)];
            const WideChild d = decodeQuantChild(quantised[n], c);
            EXPECT_EQ(d.index, k.index);
            EXPECT_EQ(d.count, k.count);
            if (k.index == ES_INVALID_INDEX && k.count == 0) {
                // Never entered (the index says absent); its bytes are lo 255, hi 0, so it decodes
                // inverted, or to a point where 255 steps vanish in the origin's rounding.
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(d.min, d.max))) << "node " << n << ": an absent slot";
                continue;
            }
            for (int a = 0; a < 3; ++a) {
                // The grid: the smallest power of two ≥ extent / 255 (double: no rounding).
                const double extent = static_cast<double>(hi[a]) - static_cast<double>(lo[a]);
                const double step = extent > 0.0 ? std::exp2(std::ceil(std::log2(extent / 255.0))) : 0.0;
                const double slack = std::max(step, std::ldexp(std::abs(static_cast<double>(lo[a])), -22)); // + float rounding of lo + q·s
                EXPECT_LE(d.min[a], k.min[a]) << "node " << n << " child " << c << " axis " << a;
                EXPECT_GE(d.max[a], k.max[a]) << "node " << n << " child " << c << " axis " << a;
                EXPECT_LE(static_cast<double>(k.min[a]) - static_cast<double>(d.min[a]), 2.0 * slack)
                    << "node " << n << " child " << c << " axis " << a;
                EXPECT_LE(static_cast<double>(d.max[a]) - static_cast<double>(k.max[a]), 2.0 * slack)
                    << "node " << n << " child " << c << " axis " << a;
            }
        }
    }
    // Counts past a byte are refused, not wrapped.
    std::vector<WideChild> big(children.begin(), children.begin() + ES_BVH_WIDTH);
    big[1].count = 256;
    big[1].index = 0;
    EXPECT_THROW((void)quantiseFourWide(big), InputError);
}

} // namespace
} // namespace eyesim::bvh
