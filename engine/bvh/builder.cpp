// Builder names and dispatch.
#include <string>

#include "bvh/builder.h"
#include "core/error.h"

namespace eyesim::bvh {

std::string_view builderName(BvhBuilder builder) {
    switch (builder) {
    case BvhBuilder::BinnedSah: return "binned-sah";
    case BvhBuilder::EmbreeHigh: return "embree-high";
    case BvhBuilder::EmbreeMedium: return "embree-medium";
    case BvhBuilder::MedianSplit: return "median-split";
    }
    return "unknown";
}

BvhBuilder parseBuilderName(std::string_view name, std::string_view what) {
    for (BvhBuilder b : {BvhBuilder::BinnedSah, BvhBuilder::EmbreeHigh, BvhBuilder::EmbreeMedium,
                         BvhBuilder::MedianSplit}) {
        if (name == builderName(b)) return b;
    }
    throw InputError(std::string(what) + ": '" + std::string(name) +
                     "' is not a BVH builder (binned-sah, embree-high, embree-medium, median-split)");
}

FlatBvh buildBvh(std::span<const Aabb> boxes, BvhBuilder builder, const BuilderSettings& settings) {
    if (settings.sahBins < 2 || settings.sahBins > 256)
        throw InputError("BVH sahBins: " + std::to_string(settings.sahBins) + " is outside 2–256");
    if (settings.maxLeafTriangles < 1 || settings.maxLeafTriangles > 32)
        throw InputError("BVH maxLeafTriangles: " + std::to_string(settings.maxLeafTriangles) +
                         " is outside 1–32");
    if (settings.maxDepth < 8 || settings.maxDepth >= ES_BVH_STACK_SIZE)
        throw InputError("BVH maxDepth: " + std::to_string(settings.maxDepth) + " is outside 8–" +
                         std::to_string(ES_BVH_STACK_SIZE - 1));
    if (settings.threads < 0 || settings.threads > 256)
        throw InputError("BVH threads: " + std::to_string(settings.threads) + " is outside 0–256");
    switch (builder) {
    case BvhBuilder::BinnedSah: return flattenBinaryTree(buildBinnedSah(boxes, settings));
    case BvhBuilder::EmbreeHigh: return flattenBinaryTree(buildEmbree(boxes, settings, true));
    case BvhBuilder::EmbreeMedium: return flattenBinaryTree(buildEmbree(boxes, settings, false));
    case BvhBuilder::MedianSplit: return flattenBinaryTree(buildMedianSplit(boxes, settings));
    }
    throw InputError("BVH builder: unknown value");
}

} // namespace eyesim::bvh
