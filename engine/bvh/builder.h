// The BVH builders, all over the same input (one box per triangle) and all giving a BinaryTree
// (bvh/binary_tree.h). buildBvh() dispatches on BvhBuilder and flattens the result.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "bvh/aabb.h"
#include "bvh/binary_tree.h"

namespace eyesim::bvh {

enum class BvhBuilder {
    BinnedSah,     // our binned SAH (binned_sah_builder.cpp)
    EmbreeHigh,    // Embree 3 rtcBuildBVH, RTC_BUILD_QUALITY_HIGH (full SAH sweep, no spatial splits)
    EmbreeMedium,  // Embree 3 rtcBuildBVH, RTC_BUILD_QUALITY_MEDIUM (binned SAH)
    MedianSplit,   // object median on the longest centroid axis: a reference, not for rendering
};

std::string_view builderName(BvhBuilder builder);
// Parses "binned-sah", "embree-high", "embree-medium", "median-split"; throws InputError naming
// `what` (a flag or field) and the valid names.
BvhBuilder parseBuilderName(std::string_view name, std::string_view what);

struct BuilderSettings {
    int sahBins = 16;              // binned SAH: bins per axis (2–256)
    int maxLeafTriangles = 8;      // leaves hold 1…maxLeafTriangles triangles; SAH decides below that
    float traversalCost = 1.0f;    // SAH cost of one node visit (tests both children's boxes)
    float intersectionCost = 1.0f; // SAH cost of one ray/triangle test
    int maxDepth = ES_BVH_STACK_SIZE - 1; // flat tree depth limit (validated: < ES_BVH_STACK_SIZE)
    int threads = 0;               // binned SAH: threads for large subtrees; 0 = hardware threads. Same tree for any value
};

// Our binned SAH (Wald 2007, "On fast construction of SAH-based bounding volume hierarchies").
BinaryTree buildBinnedSah(std::span<const Aabb> boxes, const BuilderSettings& settings);
// Embree 3's rtcBuildBVH with our node callbacks, branching factor 2.
BinaryTree buildEmbree(std::span<const Aabb> boxes, const BuilderSettings& settings, bool highQuality);
// Object-median split: the SAH-free reference for tests and benchmarks.
BinaryTree buildMedianSplit(std::span<const Aabb> boxes, const BuilderSettings& settings);

// Builds with the chosen builder and flattens (bvh/binary_tree.h).
FlatBvh buildBvh(std::span<const Aabb> boxes, BvhBuilder builder, const BuilderSettings& settings);

} // namespace eyesim::bvh
