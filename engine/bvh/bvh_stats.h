// Statistics of a flat two-wide BVH (BvhStats, bvh/gpu_scene.h): node and leaf counts, depth,
// largest leaf, and the SAH cost
//   cost = Σ_nodes Ct · A(node) / A(root) + Σ_leaves Ci · N(leaf) · A(leaf) / A(root)
// (MacDonald & Booth 1990), A = surface area, A(node) = the union of its two child boxes.
// With Ct = Ci = 1 this is the expected number of node visits plus triangle tests for a ray that
// crosses the scene's bounds, counting each two-wide node visit once.
#pragma once

#include <span>

#include "bvh/gpu_scene.h"

namespace eyesim::bvh {

// Walks the tree from node 0 (each node at most once, so corrupt trees terminate); buildMs is
// left at 0.
BvhStats measureBvh(std::span<const gpu::BvhNode> nodes, float traversalCost = 1.0f, float intersectionCost = 1.0f);

} // namespace eyesim::bvh
