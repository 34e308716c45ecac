// Embree 3's generic SAH builder (rtcBuildBVH) with our own node callbacks, branching factor 2.
// Embree builds its tree with its thread-local allocator; we then copy it into a BinaryTree,
// taking each child's box from its parent (Embree reports bounds per child slot).
#include <algorithm>
#include <cstddef>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <embree3/rtcore.h>
#include <embree3/rtcore_builder.h>

#include "bvh/builder.h"

namespace eyesim::bvh {
namespace {

struct EmbreeNode {
    bool leaf;
};
struct EmbreeInner {
    EmbreeNode header{false};
    Aabb box[2];
    const EmbreeNode* child[2] = {nullptr, nullptr};
};
struct EmbreeLeaf {
    EmbreeNode header{true};
    std::uint32_t count = 0;
    // followed by `count` triangle indices
    [[nodiscard]] const std::uint32_t* prims() const { return reinterpret_cast<const std::uint32_t*>(this + 1); }
    std::uint32_t* prims() { return reinterpret_cast<std::uint32_t*>(this + 1); }
};
static_assert(offsetof(EmbreeInner, header) == 0 && offsetof(EmbreeLeaf, header) == 0);

void* createNode(RTCThreadLocalAllocator alloc, unsigned int childCount, void*) {
    if (childCount != 2) return nullptr; // maxBranchingFactor = 2: Embree never asks for more
    void* mem = rtcThreadLocalAlloc(alloc, sizeof(EmbreeInner), 16);
    return new (mem) EmbreeInner{};
}

void setNodeChildren(void* nodePtr, void** children, unsigned int childCount, void*) {
    auto* node = static_cast<EmbreeInner*>(nodePtr);
    for (unsigned int i = 0; i < childCount && i < 2; ++i) node->child[i] = static_cast<const EmbreeNode*>(children[i]);
}

void setNodeBounds(void* nodePtr, const RTCBounds** bounds, unsigned int childCount, void*) {
    auto* node = static_cast<EmbreeInner*>(nodePtr);
    for (unsigned int i = 0; i < childCount && i < 2; ++i) {
        node->box[i].min = {bounds[i]->lower_x, bounds[i]->lower_y, bounds[i]->lower_z};
        node->box[i].max = {bounds[i]->upper_x, bounds[i]->upper_y, bounds[i]->upper_z};
    }
}

void* createLeaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count, void*) {
    void* mem = rtcThreadLocalAlloc(alloc, sizeof(EmbreeLeaf) + count * sizeof(std::uint32_t), 16);
    auto* leaf = new (mem) EmbreeLeaf{};
    leaf->count = static_cast<std::uint32_t>(count);
    for (size_t i = 0; i < count; ++i) leaf->prims()[i] = prims[i].primID;
    return leaf;
}

// Owns an Embree device and BVH for the duration of one build.
struct EmbreeBuildContext {
    RTCDevice device = nullptr;
    RTCBVH bvh = nullptr;
    EmbreeBuildContext() {
        device = rtcNewDevice(nullptr);
        if (!device) throw std::runtime_error("Embree: rtcNewDevice failed");
        bvh = rtcNewBVH(device);
    }
    ~EmbreeBuildContext() {
        if (bvh) rtcReleaseBVH(bvh);
        rtcReleaseDevice(device);
    }
    EmbreeBuildContext(const EmbreeBuildContext&) = delete;
    EmbreeBuildContext& operator=(const EmbreeBuildContext&) = delete;
};

} // namespace

BinaryTree buildEmbree(std::span<const Aabb> boxes, const BuilderSettings& settings, bool highQuality) {
    BinaryTree tree;
    if (boxes.empty()) return tree;

    std::vector<RTCBuildPrimitive> prims(boxes.size());
    Aabb rootBox;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Aabb& b = boxes[i];
        prims[i] = RTCBuildPrimitive{b.min.x, b.min.y, b.min.z, 0u, b.max.x, b.max.y, b.max.z,
                                     static_cast<unsigned int>(i)};
        rootBox.grow(b);
    }

    EmbreeBuildContext ctx;
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.buildQuality = highQuality ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
    args.maxBranchingFactor = 2;
    args.maxDepth = static_cast<unsigned int>(settings.maxDepth);
    args.sahBlockSize = 1;
    args.minLeafSize = 1;
    args.maxLeafSize = static_cast<unsigned int>(settings.maxLeafTriangles);
    args.traversalCost = settings.traversalCost;
    args.intersectionCost = settings.intersectionCost;
    args.bvh = ctx.bvh;
    args.primitives = prims.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = prims.size(); // no room for spatial splits: one slot per triangle
    args.createNode = createNode;
    args.setNodeChildren = setNodeChildren;
    args.setNodeBounds = setNodeBounds;
    args.createLeaf = createLeaf;
    args.splitPrimitive = nullptr;
    const auto* root = static_cast<const EmbreeNode*>(rtcBuildBVH(&args));
    if (!root) {
        throw std::runtime_error("Embree: rtcBuildBVH failed (error " +
                                 std::to_string(static_cast<int>(rtcGetDeviceError(ctx.device))) + ")");
    }

    // Copy Embree's pointer tree into the BinaryTree, depth first.
    tree.primitiveOrder.reserve(boxes.size());
    tree.nodes.reserve(2 * boxes.size() / std::max(1, settings.maxLeafTriangles / 2) + 1);
    tree.nodes.push_back(BinaryNode{rootBox, 0, 0, 0, 0});
    std::vector<std::pair<const EmbreeNode*, std::uint32_t>> work{{root, 0u}};
    while (!work.empty()) {
        const auto [src, dst] = work.back();
        work.pop_back();
        if (src->leaf) {
            const auto* leaf = reinterpret_cast<const EmbreeLeaf*>(src);
            tree.nodes[dst].first = static_cast<std::uint32_t>(tree.primitiveOrder.size());
            tree.nodes[dst].count = leaf->count;
            tree.primitiveOrder.insert(tree.primitiveOrder.end(), leaf->prims(), leaf->prims() + leaf->count);
            continue;
        }
        const auto* inner = reinterpret_cast<const EmbreeInner*>(src);
        const auto left = static_cast<std::uint32_t>(tree.nodes.size());
        tree.nodes.push_back(BinaryNode{inner->box[0], 0, 0, 0, 0});
        tree.nodes.push_back(BinaryNode{inner->box[1], 0, 0, 0, 0});
        tree.nodes[dst].left = left;
        tree.nodes[dst].right = left + 1;
        work.emplace_back(inner->child[1], left + 1);
        work.emplace_back(inner->child[0], left);
    }
    if (tree.primitiveOrder.size() != boxes.size())
        throw std::runtime_error("Embree: rtcBuildBVH leaves hold " + std::to_string(tree.primitiveOrder.size()) +
                                 " of " + std::to_string(boxes.size()) + " triangles");
    return tree;
}

} // namespace eyesim::bvh
