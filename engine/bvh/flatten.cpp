// Binary tree → two-wide GPU nodes (Aila & Laine 2009 layout, glsl/shared/scene_layout.h).
#include <utility>

#include "bvh/binary_tree.h"

namespace eyesim::bvh {
namespace {

struct ChildSlot {
    glm::vec3 min;
    glm::vec3 max;
    std::uint32_t index;
    std::uint32_t count;
};

ChildSlot absentChild() {
    const Aabb empty;
    return {empty.min, empty.max, ES_INVALID_INDEX, 0u};
}

gpu::BvhNode makeNode(const ChildSlot& l, const ChildSlot& r) {
    gpu::BvhNode n{};
    n.leftMin = l.min;
    n.left = l.index;
    n.leftMax = l.max;
    n.leftCount = l.count;
    n.rightMin = r.min;
    n.right = r.index;
    n.rightMax = r.max;
    n.rightCount = r.count;
    return n;
}

} // namespace

FlatBvh flattenBinaryTree(const BinaryTree& tree) {
    FlatBvh flat;
    flat.triangleOrder = tree.primitiveOrder;
    if (tree.nodes.empty()) {
        flat.nodes.push_back(makeNode(absentChild(), absentChild()));
        return flat;
    }
    const BinaryNode& root = tree.nodes[0];
    if (root.isLeaf()) {
        flat.nodes.push_back(makeNode({root.box.min, root.box.max, root.first, root.count}, absentChild()));
        return flat;
    }

    // Pre-order: a node's GPU index is allocated when its parent is written, so both children of a
    // node are adjacent; work items are (binary node, its GPU index).
    flat.nodes.reserve(tree.nodes.size() / 2 + 1);
    flat.nodes.emplace_back();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> work{{0u, 0u}};
    while (!work.empty()) {
        const auto [binaryIndex, gpuIndex] = work.back();
        work.pop_back();
        const BinaryNode& node = tree.nodes[binaryIndex];
        ChildSlot slots[2];
        const std::uint32_t children[2] = {node.left, node.right};
        for (int c = 0; c < 2; ++c) {
            const BinaryNode& child = tree.nodes[children[c]];
            if (child.isLeaf()) {
                slots[c] = {child.box.min, child.box.max, child.first, child.count};
            } else {
                const auto childGpu = static_cast<std::uint32_t>(flat.nodes.size());
                flat.nodes.emplace_back();
                slots[c] = {child.box.min, child.box.max, childGpu, 0u};
            }
        }
        flat.nodes[gpuIndex] = makeNode(slots[0], slots[1]);
        // Right pushed first so the left subtree is written next.
        for (int c = 1; c >= 0; --c) {
            if (slots[c].count == 0) work.emplace_back(children[c], slots[c].index);
        }
    }
    return flat;
}

} // namespace eyesim::bvh
