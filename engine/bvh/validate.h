// The check before anything is uploaded (SPEC §3): every node child index, leaf triangle range,
// material index and texture layer against the array sizes; the tree reachable from node 0 is
// acyclic (each node entered from exactly one parent) with depth < ES_BVH_STACK_SIZE; boxes and
// vertices are finite; absent children are marked as scene_layout.h says. Throws InputError
// naming the array, element, field, value and valid range, e.g.
//   "GPU scene: nodes[12].right: 4000 is out of range (3999 nodes)".
#pragma once

#include "bvh/gpu_scene.h"

namespace eyesim::bvh {

void validateGpuScene(const GpuScene& scene);

} // namespace eyesim::bvh
