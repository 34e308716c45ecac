// Object-median builder: each node splits its triangles in half by centroid along the longest
// axis of the centroid bounds, until leaves hold at most maxLeafTriangles. It ignores surface
// area, so it is the reference the SAH builders must beat (tests/bvh, bench/bvh_build_bench.cpp).
#include <algorithm>
#include <numeric>
#include <vector>

#include "bvh/builder.h"

namespace eyesim::bvh {

BinaryTree buildMedianSplit(std::span<const Aabb> boxes, const BuilderSettings& settings) {
    BinaryTree tree;
    const std::size_t n = boxes.size();
    if (n == 0) return tree;
    const auto maxLeaf = static_cast<std::uint32_t>(settings.maxLeafTriangles);

    std::vector<glm::vec3> centroids(n);
    Aabb rootBox;
    for (std::size_t i = 0; i < n; ++i) {
        centroids[i] = boxes[i].centroid();
        rootBox.grow(boxes[i]);
    }
    std::vector<std::uint32_t>& order = tree.primitiveOrder;
    order.resize(n);
    std::iota(order.begin(), order.end(), 0u);
    tree.nodes.push_back(BinaryNode{rootBox, 0, 0, 0, 0});

    struct Task {
        std::uint32_t node, begin, end;
    };
    std::vector<Task> tasks{{0u, 0u, static_cast<std::uint32_t>(n)}};
    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        const std::uint32_t count = task.end - task.begin;
        if (count <= maxLeaf) {
            tree.nodes[task.node].first = task.begin;
            tree.nodes[task.node].count = count;
            continue;
        }
        Aabb centroidBox;
        for (std::uint32_t i = task.begin; i < task.end; ++i) centroidBox.grow(centroids[order[i]]);
        const glm::vec3 e = centroidBox.extent();
        const int axis = (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2);
        const std::uint32_t mid = task.begin + count / 2;
        std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
                         [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
        Aabb leftBox;
        Aabb rightBox;
        for (std::uint32_t i = task.begin; i < mid; ++i) leftBox.grow(boxes[order[i]]);
        for (std::uint32_t i = mid; i < task.end; ++i) rightBox.grow(boxes[order[i]]);
        const auto leftIndex = static_cast<std::uint32_t>(tree.nodes.size());
        tree.nodes.push_back(BinaryNode{leftBox, 0, 0, 0, 0});
        tree.nodes.push_back(BinaryNode{rightBox, 0, 0, 0, 0});
        tree.nodes[task.node].left = leftIndex;
        tree.nodes[task.node].right = leftIndex + 1;
        tasks.push_back({leftIndex + 1, mid, task.end});
        tasks.push_back({leftIndex, task.begin, mid});
    }
    return tree;
}

} // namespace eyesim::bvh
