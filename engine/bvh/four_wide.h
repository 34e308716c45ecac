// The two-wide BVH (bvh/triangle_bvh.h) collapsed into four-wide nodes for the GPU's closest-hit
// traversal (glsl/bvh_traverse.glsl; docs/performance.md, attempts 16 and 18: 1.04–1.26× the
// two-wide rate on llvmpipe, and quantised boxes 1.07–1.09× more). Each wide node starts from a
// binary node's two children and, while it has fewer than four, replaces its interior child with
// the largest box surface by that child's two children (the collapse of Wald, Benthin & Boulos
// 2008). Leaves, boxes and the triangle order are the binary tree's; only interior levels merge.
// Wide node 0 is the root; every interior child's index is greater than its parent's, so the
// tree cannot loop. The GPU reads the nodes with their boxes quantised to a byte per plane
// (gpu::BvhQuantNode, after Ylitie, Karras & Laine 2017's compressed wide BVH).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "glsl/shared/scene_layout.h"

namespace eyesim::bvh {

// One child of a four-wide node in full precision; node n is children [4n, 4n + 4). count == 0:
// an interior child, `index` the wide node; count > 0: a leaf holding triangles [index, index +
// count); absent: count 0, index ES_INVALID_INDEX, an inverted box.
struct WideChild {
    glm::vec3 min;
    std::uint32_t index;
    glm::vec3 max;
    std::uint32_t count;
};

// `nodes` must be a validated two-wide BVH (validateTriangleBvh); empty gives empty. A tree whose
// merged form could overflow the traversal's ES_BVH_STACK_SIZE stack stays two-wide (at most two
// children per node).
[[nodiscard]] std::vector<WideChild> collapseToFourWide(std::span<const gpu::BvhNode> nodes);

// Checks `wide` against the triangle count: every interior index names a later node, every leaf
// range lies inside [0, triangleCount), boxes are finite or absent, the stack suffices. Throws
// InputError naming the element, e.g. "GPU scene: wideNodes[13][2].index: 9 is not a node after
// this one (13–400)".
void validateFourWide(std::span<const WideChild> wide, std::size_t triangleCount);

// `wide` (collapseToFourWide's output) with every node's child boxes quantised to a byte per
// plane on a power-of-two grid from the node's own box. Each decoded box contains the child's
// float box — minima rounded down, maxima up, checked in the float arithmetic the GPU decodes
// with — so traversal may visit a little more, never miss. Indices and counts are copied; a leaf
// of more than 255 triangles throws (the builders cap leaves at 32).
[[nodiscard]] std::vector<gpu::BvhQuantNode> quantiseFourWide(std::span<const WideChild> wide);

// Child c of `node` as the GPU decodes it (box, index, count).
[[nodiscard]] WideChild decodeQuantChild(const gpu::BvhQuantNode& node, int c);

// validateFourWide's checks on the decoded children, plus finite origins and exponent bytes in
// 1…254 (so every scale is a normal float).
void validateQuantisedFourWide(std::span<const gpu::BvhQuantNode> nodes, std::size_t triangleCount);

} // namespace eyesim::bvh
