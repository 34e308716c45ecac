#include <algorithm>
#include <utility>
#include <vector>

#include "bvh/aabb.h"
#include "bvh/bvh_stats.h"

namespace eyesim::bvh {
namespace {

bool present(std::uint32_t index, std::uint32_t count, std::size_t nodeCount) {
    return count > 0 || index < nodeCount;
}

Aabb boxOf(const glm::vec3& mn, const glm::vec3& mx) {
    Aabb b;
    b.min = mn;
    b.max = mx;
    return b;
}

} // namespace

BvhStats measureBvh(std::span<const gpu::BvhNode> nodes, float traversalCost, float intersectionCost) {
    BvhStats stats;
    if (nodes.empty()) return stats;
    const std::size_t n = nodes.size();

    auto nodeBox = [&](const gpu::BvhNode& node) {
        Aabb b;
        if (present(node.left, node.leftCount, n)) b.grow(boxOf(node.leftMin, node.leftMax));
        if (present(node.right, node.rightCount, n)) b.grow(boxOf(node.rightMin, node.rightMax));
        return b;
    };
    const float rootArea = nodeBox(nodes[0]).area();
    const double invRoot = rootArea > 0.0f ? 1.0 / static_cast<double>(rootArea) : 0.0;

    std::vector<bool> seen(n, false);
    std::vector<std::pair<std::uint32_t, int>> work{{0u, 1}};
    double cost = 0.0;
    while (!work.empty()) {
        const auto [index, depth] = work.back();
        work.pop_back();
        if (index >= n || seen[index]) continue;
        seen[index] = true;
        const gpu::BvhNode& node = nodes[index];
        ++stats.nodes;
        stats.depth = std::max(stats.depth, depth);
        cost += static_cast<double>(traversalCost) * static_cast<double>(nodeBox(node).area()) * invRoot;
        const std::uint32_t childIndex[2] = {node.left, node.right};
        const std::uint32_t childCount[2] = {node.leftCount, node.rightCount};
        const Aabb childBox[2] = {boxOf(node.leftMin, node.leftMax), boxOf(node.rightMin, node.rightMax)};
        for (int c = 0; c < 2; ++c) {
            if (childCount[c] > 0) {
                ++stats.leaves;
                stats.maxLeafTriangles = std::max<std::size_t>(stats.maxLeafTriangles, childCount[c]);
                cost += static_cast<double>(intersectionCost) * childCount[c] * static_cast<double>(childBox[c].area()) * invRoot;
            } else if (childIndex[c] < n) {
                work.emplace_back(childIndex[c], depth + 1);
            }
        }
    }
    stats.sahCost = cost;
    return stats;
}

} // namespace eyesim::bvh
