#include "bvh/four_wide.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/error.h"

namespace eyesim::bvh {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InputError("GPU scene: " + what); }

float halfArea(const WideChild& c) {
    const glm::vec3 d = glm::max(c.max - c.min, glm::vec3(0.0f));
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

WideChild absent() {
    WideChild c{};
    c.min = glm::vec3(std::numeric_limits<float>::max());
    c.max = glm::vec3(-std::numeric_limits<float>::max());
    c.index = ES_INVALID_INDEX;
    c.count = 0;
    return c;
}

// The collapse with at most `width` children per node (2: one wide node per binary node).
std::vector<WideChild> collapse(std::span<const gpu::BvhNode> nodes, std::size_t width) {
    auto childrenOf = [&](std::uint32_t n) {
        const gpu::BvhNode& b = nodes[n];
        return std::array<WideChild, 2>{WideChild{b.leftMin, b.left, b.leftMax, b.leftCount},
                                        WideChild{b.rightMin, b.right, b.rightMax, b.rightCount}};
    };
    auto isInterior = [](const WideChild& c) { return c.count == 0 && c.index != ES_INVALID_INDEX; };
    std::vector<WideChild> out(ES_BVH_WIDTH, absent());
    std::vector<std::pair<std::uint32_t, std::size_t>> work{{0u, 0u}}; // (binary node, wide node)
    std::vector<WideChild> kids;
    while (!work.empty()) {
        const auto [binary, wideNode] = work.back();
        work.pop_back();
        kids.clear();
        for (const WideChild& c : childrenOf(binary))
            if (c.count > 0 || isInterior(c)) kids.push_back(c);
        while (kids.size() < width) {
            std::size_t widest = kids.size();
            for (std::size_t k = 0; k < kids.size(); ++k)
                if (isInterior(kids[k]) && (widest == kids.size() || halfArea(kids[k]) > halfArea(kids[widest]))) widest = k;
            if (widest == kids.size()) break;
            const std::uint32_t inner = kids[widest].index;
            kids.erase(kids.begin() + static_cast<std::ptrdiff_t>(widest));
            for (const WideChild& c : childrenOf(inner))
                if (c.count > 0 || isInterior(c)) kids.push_back(c);
        }
        for (std::size_t k = 0; k < kids.size(); ++k) {
            WideChild& w = out[wideNode * ES_BVH_WIDTH + k];
            w.min = kids[k].min;
            w.max = kids[k].max;
            w.count = kids[k].count;
            if (kids[k].count > 0) {
                w.index = kids[k].index;
            } else {
                const std::size_t next = out.size() / ES_BVH_WIDTH;
                w.index = static_cast<std::uint32_t>(next);
                work.emplace_back(kids[k].index, next);
                out.resize(out.size() + ES_BVH_WIDTH, absent());
            }
        }
    }
    return out;
}

// The most entries the traversal's stack can hold: entering a node pushes all its hit interior
// children but the nearest, so a path needs the sum of (interior children − 1). `child(n, k)` is
// child k of node n as a WideChild; interior children have larger indices than their node.
template <class ChildOf>
std::size_t stackNeed(std::size_t count, const ChildOf& child) {
    std::vector<std::size_t> need(count, 0);
    for (std::size_t n = count; n-- > 0;) {
        std::size_t interior = 0;
        std::size_t deepest = 0;
        for (int k = 0; k < ES_BVH_WIDTH; ++k) {
            const WideChild c = child(n, k);
            if (c.count == 0 && c.index != ES_INVALID_INDEX) {
                ++interior;
                deepest = std::max(deepest, need[c.index]);
            }
        }
        need[n] = (interior > 0 ? interior - 1 : 0) + deepest;
    }
    return count > 0 ? need[0] : 0;
}

std::size_t stackNeed(std::span<const WideChild> wide) {
    return stackNeed(wide.size() / ES_BVH_WIDTH, [&](std::size_t n, int k) { return wide[n * ES_BVH_WIDTH + k]; });
}

// The checks validateFourWide documents, on `count` nodes whose children `child(n, k)` gives;
// `name` prefixes every message ("wideNodes").
template <class ChildOf>
void validateChildren(std::size_t nodeCount, const ChildOf& child, std::size_t triangleCount, const std::string& name) {
    for (std::size_t n = 0; n < nodeCount; ++n) {
        for (int k = 0; k < ES_BVH_WIDTH; ++k) {
            const WideChild c = child(n, k);
            const std::string where = name + "[" + std::to_string(n) + "][" + std::to_string(k) + "]";
            const bool present = c.count > 0 || c.index != ES_INVALID_INDEX;
            if (!present) continue;
            for (int a = 0; a < 3; ++a)
                if (!std::isfinite(c.min[a]) || !std::isfinite(c.max[a])) fail(where + ": a box bound is not finite");
            if (c.count > 0) {
                if (c.index >= triangleCount || c.count > triangleCount - c.index)
                    fail(where + ": triangles " + std::to_string(c.index) + " + " + std::to_string(c.count) +
                         " run past the " + std::to_string(triangleCount) + " triangles");
            } else if (c.index <= n || c.index >= nodeCount) {
                fail(where + ".index: " + std::to_string(c.index) + " is not a node after this one (" + std::to_string(n) +
                     "–" + std::to_string(nodeCount) + ")");
            }
        }
    }
    const std::size_t need = stackNeed(nodeCount, child);
    if (need >= ES_BVH_STACK_SIZE)
        fail(name + ": the tree needs " + std::to_string(need) + " stack entries, the traversal has " +
             std::to_string(ES_BVH_STACK_SIZE));
}

// The float the GPU decodes for quantised plane q: origin + q · scale (q · scale is exact).
float decodePlane(float origin, std::uint32_t q, float scale) { return origin + static_cast<float>(q) * scale; }

float scaleOf(std::uint32_t exponent) { return std::bit_cast<float>(exponent << 23); }

std::uint32_t byteOf(std::uint32_t word, int c) { return (word >> (8 * c)) & 0xFFu; }

// The smallest exponent byte whose 255 steps from `low` reach `high` in float arithmetic.
std::uint32_t exponentFor(float low, float high) {
    std::uint32_t e = 1;
    const double step = (static_cast<double>(high) - static_cast<double>(low)) / 255.0;
    if (step > 0.0) {
        int exp2 = 0;
        (void)std::frexp(step, &exp2); // step = m · 2^exp2, m in [0.5, 1): 2^(exp2 − 1) ≤ step < 2^exp2
        e = static_cast<std::uint32_t>(std::clamp(exp2 - 1 + 127, 1, 254));
    }
    while (e < 254 && decodePlane(low, 255, scaleOf(e)) < high) ++e;
    return e;
}

} // namespace

std::vector<WideChild> collapseToFourWide(std::span<const gpu::BvhNode> nodes) {
    if (nodes.empty()) return {};
    // A tree so unbalanced that merging could overflow the traversal's fixed stack (the binary
    // tree's depth < ES_BVH_STACK_SIZE guarantees it for unmerged nodes) is kept two-wide.
    std::vector<WideChild> wide;
    for (const std::size_t width : {std::size_t{ES_BVH_WIDTH}, std::size_t{2}}) {
        wide = collapse(nodes, width);
        if (stackNeed(wide) < ES_BVH_STACK_SIZE) break;
    }
    return wide;
}

void validateFourWide(std::span<const WideChild> wide, std::size_t triangleCount) {
    if (wide.size() % ES_BVH_WIDTH != 0)
        fail("wideNodes: " + std::to_string(wide.size()) + " children is not a multiple of " + std::to_string(ES_BVH_WIDTH));
    validateChildren(
        wide.size() / ES_BVH_WIDTH, [&](std::size_t n, int k) { return wide[n * ES_BVH_WIDTH + k]; }, triangleCount,
        "wideNodes");
}

std::vector<gpu::BvhQuantNode> quantiseFourWide(std::span<const WideChild> wide) {
    std::vector<gpu::BvhQuantNode> out(wide.size() / ES_BVH_WIDTH);
    for (std::size_t n = 0; n < out.size(); ++n) {
        const std::span<const WideChild> kids = wide.subspan(n * ES_BVH_WIDTH, ES_BVH_WIDTH);
        auto present = [](const WideChild& c) { return c.count > 0 || c.index != ES_INVALID_INDEX; };
        glm::vec3 low(std::numeric_limits<float>::max());
        glm::vec3 high(-std::numeric_limits<float>::max());
        for (const WideChild& c : kids) {
            if (!present(c)) continue;
            low = glm::min(low, c.min);
            high = glm::max(high, c.max);
        }
        gpu::BvhQuantNode& q = out[n];
        q.origin = glm::vec3(0.0f);
        q.exponents = 127u | 127u << 8 | 127u << 16;
        if (low.x <= high.x && low.y <= high.y && low.z <= high.z) {
            q.origin = low;
            q.exponents = 0;
            for (int a = 0; a < 3; ++a) q.exponents |= exponentFor(low[a], high[a]) << (8 * a);
        }
        q.lo = glm::uvec4(0u);
        q.hi = glm::uvec4(0u);
        for (int c = 0; c < ES_BVH_WIDTH; ++c) {
            const WideChild& k = kids[static_cast<std::size_t>(c)];
            q.index[c] = k.index;
            if (k.count > 255)
                fail("wideNodes[" + std::to_string(n) + "][" + std::to_string(c) + "]: a leaf of " + std::to_string(k.count) +
                     " triangles does not fit the quantised node's count byte (at most 255)");
            q.lo.w |= k.count << (8 * c);
            for (int a = 0; a < 3; ++a) {
                std::uint32_t qlo = 255;
                std::uint32_t qhi = 0; // absent: an inverted box
                if (present(k)) {
                    const float s = scaleOf(byteOf(q.exponents, a));
                    const float o = q.origin[a];
                    // Round the minimum down and the maximum up on the grid, then step until the
                    // decoded float really lies outside the child's box (the division rounds).
                    qlo = static_cast<std::uint32_t>(std::clamp(std::floor((k.min[a] - o) / s), 0.0f, 255.0f));
                    while (qlo > 0 && decodePlane(o, qlo, s) > k.min[a]) --qlo;
                    qhi = static_cast<std::uint32_t>(std::clamp(std::ceil((k.max[a] - o) / s), 0.0f, 255.0f));
                    while (qhi < 255 && decodePlane(o, qhi, s) < k.max[a]) ++qhi;
                }
                q.lo[a] |= qlo << (8 * c);
                q.hi[a] |= qhi << (8 * c);
            }
        }
    }
    return out;
}

WideChild decodeQuantChild(const gpu::BvhQuantNode& node, int c) {
    WideChild out{};
    for (int a = 0; a < 3; ++a) {
        const float s = scaleOf(byteOf(node.exponents, a));
        out.min[a] = decodePlane(node.origin[a], byteOf(node.lo[a], c), s);
        out.max[a] = decodePlane(node.origin[a], byteOf(node.hi[a], c), s);
    }
    out.index = node.index[c];
    out.count = byteOf(node.lo.w, c);
    return out;
}

void validateQuantisedFourWide(std::span<const gpu::BvhQuantNode> nodes, std::size_t triangleCount) {
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        const std::string where = "wideNodes[" + std::to_string(n) + "]";
        for (int a = 0; a < 3; ++a) {
            if (!std::isfinite(nodes[n].origin[a])) fail(where + ".origin: a coordinate is not finite");
            const std::uint32_t e = byteOf(nodes[n].exponents, a);
            if (e < 1 || e > 254)
                fail(where + ".exponents: byte " + std::to_string(a) + " is " + std::to_string(e) + ", outside 1–254");
        }
    }
    validateChildren(
        nodes.size(), [&](std::size_t n, int k) { return decodeQuantChild(nodes[n], k); }, triangleCount, "wideNodes");
}

} // namespace eyesim::bvh
