// The builders' common output: a binary BVH over triangle bounds, before flattening into the
// two-wide GPU node of glsl/shared/scene_layout.h. Every builder (engine/bvh/builder.h) produces
// one; flatten.cpp turns it into gpu::BvhNode arrays.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh/aabb.h"
#include "glsl/shared/scene_layout.h"

namespace eyesim::bvh {

// One node. Interior: `left`/`right` index BinaryTree::nodes, count == 0.
// Leaf: triangles primitiveOrder[first, first + count), count > 0.
struct BinaryNode {
    Aabb box;
    std::uint32_t left = 0;
    std::uint32_t right = 0;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    [[nodiscard]] bool isLeaf() const { return count > 0; }
};

struct BinaryTree {
    std::vector<BinaryNode> nodes;            // nodes[0] is the root (empty when there are no triangles)
    std::vector<std::uint32_t> primitiveOrder; // input triangle index for each leaf slot, leaves contiguous
};

// The flat two-wide form: GPU nodes plus the input triangle index for each leaf-order slot.
struct FlatBvh {
    std::vector<gpu::BvhNode> nodes;           // node 0 is the root; always at least one node
    std::vector<std::uint32_t> triangleOrder;  // triangleOrder[i] = input triangle stored at leaf slot i
};

// Flattens a binary tree: every interior binary node becomes one gpu::BvhNode holding both
// children's boxes; leaves live in their parent's child slot. A tree whose root is a leaf gives
// one node with the leaf on the left and an absent right child; an empty tree gives one node
// with both children absent (count 0, index ES_INVALID_INDEX, inverted box).
FlatBvh flattenBinaryTree(const BinaryTree& tree);

} // namespace eyesim::bvh
