// Binned SAH builder (Wald 2007, "On fast construction of SAH-based bounding volume
// hierarchies"): at each node the triangle centroids are binned along each axis and the split
// plane with the lowest surface-area-heuristic cost (MacDonald & Booth 1990)
//   C = Ct + Ci · (A_L·N_L + A_R·N_R) / A
// is compared with the cost of a leaf, Ci · N. Leaves never exceed maxLeafTriangles; where the
// SAH split would make the tree deeper than maxDepth allows, the node falls back to an object
// median split, which bounds the remaining depth by log2(N / maxLeafTriangles).
// Large subtrees (≥ kParallelTriangles) are built on extra std::threads, one per spare hardware
// thread; the tree is the same for any thread count.
#include <algorithm>
#include <exception>
#include <memory>
#include <numeric>
#include <thread>
#include <vector>

#include "bvh/builder.h"

namespace eyesim::bvh {
namespace {

// Interior levels an object-median subtree over n triangles needs.
int medianLevels(std::size_t n, std::size_t maxLeaf) {
    int levels = 0;
    while (n > maxLeaf) {
        n = (n + 1) / 2;
        ++levels;
    }
    return levels;
}

struct Bin {
    Aabb box;         // union of the triangles' boxes
    Aabb centroidBox; // union of their centroids
    std::uint32_t count = 0;
};

struct Task {
    std::uint32_t node;
    std::uint32_t begin;
    std::uint32_t end;
    int depth;        // depth of `node` in the flat tree (the root is 1)
    Aabb centroidBox; // bounds of the centroids of triangles [begin, end)
};

struct Split {
    int axis = -1;
    int bin = 0; // triangles in bins [0, bin) go left
    float cost = 0.0f;
};

int binOf(float c, float lo, float scale, int bins) {
    const int b = static_cast<int>((c - lo) * scale);
    return std::clamp(b, 0, bins - 1);
}

struct Inputs {
    std::span<const Aabb> boxes;
    const std::vector<glm::vec3>& centroids;
    const BuilderSettings& settings;
};

constexpr std::uint32_t kParallelTriangles = 50000;

struct Spawner;

// Builds the subtree of `root` (whose node is nodes[root.node]) over order[root.begin, root.end).
void buildSubtree(const Inputs& in, std::vector<std::uint32_t>& order, std::vector<BinaryNode>& nodes, const Task& root,
                  Spawner* spawner);

// Hands large right subtrees to extra threads. Each builds into its own node array over its own
// (disjoint) range of `order`; merge() grafts them into the main tree afterwards.
struct Spawner {
    struct Job {
        std::uint32_t parentNode; // the placeholder node in the main tree
        std::vector<BinaryNode> nodes;
        std::exception_ptr error;
        std::thread thread;
    };
    std::size_t maxJobs;
    std::vector<std::unique_ptr<Job>> jobs;

    bool trySpawn(const Inputs& in, std::vector<std::uint32_t>& order, const Task& task, const Aabb& box) {
        if (jobs.size() >= maxJobs || task.end - task.begin < kParallelTriangles) return false;
        auto job = std::make_unique<Job>();
        job->parentNode = task.node;
        job->nodes.push_back(BinaryNode{box, 0, 0, 0, 0});
        Job* j = job.get();
        const Task local{0u, task.begin, task.end, task.depth, task.centroidBox};
        j->thread = std::thread([&in, &order, j, local] {
            try {
                buildSubtree(in, order, j->nodes, local, nullptr);
            } catch (...) {
                j->error = std::current_exception();
            }
        });
        jobs.push_back(std::move(job));
        return true;
    }

    void joinAll() {
        for (auto& j : jobs)
            if (j->thread.joinable()) j->thread.join();
    }

    void merge(std::vector<BinaryNode>& nodes) {
        joinAll();
        for (auto& j : jobs)
            if (j->error) std::rethrow_exception(j->error);
        for (auto& j : jobs) {
            // Subtree node 0 becomes the placeholder; node k ≥ 1 is appended at offset + k − 1.
            const auto offset = static_cast<std::uint32_t>(nodes.size());
            auto map = [&](std::uint32_t k) { return k == 0 ? j->parentNode : offset + k - 1; };
            for (BinaryNode& b : j->nodes) {
                if (!b.isLeaf()) {
                    b.left = map(b.left);
                    b.right = map(b.right);
                }
            }
            nodes[j->parentNode] = j->nodes[0];
            nodes.insert(nodes.end(), j->nodes.begin() + 1, j->nodes.end());
        }
    }

    ~Spawner() { joinAll(); }
};

void buildSubtree(const Inputs& in, std::vector<std::uint32_t>& order, std::vector<BinaryNode>& nodes, const Task& root,
                  Spawner* spawner) {
    const std::span<const Aabb> boxes = in.boxes;
    const std::vector<glm::vec3>& centroids = in.centroids;
    const BuilderSettings& settings = in.settings;
    const int bins = settings.sahBins;
    const auto binCount = static_cast<std::size_t>(bins);
    const auto maxLeaf = static_cast<std::size_t>(settings.maxLeafTriangles);
    const float ct = settings.traversalCost;
    const float ci = settings.intersectionCost;

    // Bins of all three axes, filled in one pass over a node's triangles.
    std::vector<Bin> binData(3 * binCount);
    std::vector<float> rightArea(binCount);
    std::vector<std::uint32_t> rightCount(binCount);
    std::vector<Task> tasks{root};

    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        const std::uint32_t count = task.end - task.begin;
        const Aabb nodeBox = nodes[task.node].box;
        const Aabb& centroidBox = task.centroidBox;
        const glm::vec3 lo = centroidBox.min;
        const glm::vec3 extent = centroidBox.extent();
        glm::vec3 scale(0.0f);
        for (int a = 0; a < 3; ++a) scale[a] = extent[a] > 0.0f ? static_cast<float>(bins) / extent[a] : 0.0f;

        // Find the SAH-best bin boundary over the three axes.
        Split best;
        const float nodeArea = nodeBox.area();
        const float invArea = nodeArea > 0.0f ? 1.0f / nodeArea : 0.0f;
        if (count > 1) {
            std::fill(binData.begin(), binData.end(), Bin{});
            for (std::uint32_t i = task.begin; i < task.end; ++i) {
                const std::uint32_t p = order[i];
                const glm::vec3& c = centroids[p];
                for (int a = 0; a < 3; ++a) {
                    Bin& b = binData[static_cast<std::size_t>(a) * binCount +
                                     static_cast<std::size_t>(binOf(c[a], lo[a], scale[a], bins))];
                    b.box.grow(boxes[p]);
                    b.centroidBox.grow(c);
                    ++b.count;
                }
            }
            for (int axis = 0; axis < 3; ++axis) {
                if (!(extent[axis] > 0.0f)) continue;
                const Bin* axisBins = &binData[static_cast<std::size_t>(axis) * binCount];
                // Right-to-left sweep: area and count of bins [k, bins).
                Aabb acc;
                std::uint32_t accCount = 0;
                for (int k = bins - 1; k >= 1; --k) {
                    acc.grow(axisBins[k].box);
                    accCount += axisBins[k].count;
                    rightArea[static_cast<std::size_t>(k)] = acc.area();
                    rightCount[static_cast<std::size_t>(k)] = accCount;
                }
                // Left-to-right sweep: evaluate the boundary before bin k.
                Aabb left;
                std::uint32_t leftCount = 0;
                for (int k = 1; k < bins; ++k) {
                    left.grow(axisBins[k - 1].box);
                    leftCount += axisBins[k - 1].count;
                    const std::uint32_t rc = rightCount[static_cast<std::size_t>(k)];
                    if (leftCount == 0 || rc == 0) continue;
                    const float cost = ct + ci *
                                                (left.area() * static_cast<float>(leftCount) +
                                                 rightArea[static_cast<std::size_t>(k)] * static_cast<float>(rc)) *
                                                invArea;
                    if (best.axis < 0 || cost < best.cost) best = {axis, k, cost};
                }
            }
        }

        const float leafCost = ci * static_cast<float>(count);
        const bool fitsLeaf = count <= maxLeaf;
        if (count == 1 || (fitsLeaf && (best.axis < 0 || leafCost <= best.cost))) {
            BinaryNode& leaf = nodes[task.node];
            leaf.first = task.begin;
            leaf.count = count;
            continue;
        }

        // Partition by the SAH split (child boxes come from the bins); fall back to the object
        // median where there is no usable SAH split (all centroids equal) or where it would
        // exceed the depth limit.
        std::uint32_t mid = task.begin;
        Aabb childBox[2];
        Aabb childCentroids[2];
        if (best.axis >= 0) {
            const int axis = best.axis;
            const Bin* axisBins = &binData[static_cast<std::size_t>(axis) * binCount];
            std::uint32_t leftCount = 0;
            for (int k = 0; k < bins; ++k) {
                const int side = k < best.bin ? 0 : 1;
                childBox[side].grow(axisBins[k].box);
                childCentroids[side].grow(axisBins[k].centroidBox);
                if (side == 0) leftCount += axisBins[k].count;
            }
            mid = task.begin + leftCount;
            const std::size_t larger = std::max(mid - task.begin, task.end - mid);
            if (task.depth + medianLevels(larger, maxLeaf) > settings.maxDepth) {
                mid = task.begin;
            } else {
                std::partition(order.begin() + task.begin, order.begin() + task.end, [&](std::uint32_t p) {
                    return binOf(centroids[p][axis], lo[axis], scale[axis], bins) < best.bin;
                });
            }
        }
        if (mid == task.begin || mid == task.end) {
            const int axis = (extent.x >= extent.y && extent.x >= extent.z) ? 0 : (extent.y >= extent.z ? 1 : 2);
            mid = task.begin + count / 2;
            std::nth_element(order.begin() + task.begin, order.begin() + mid, order.begin() + task.end,
                             [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
            for (int side = 0; side < 2; ++side) {
                childBox[side] = Aabb{};
                childCentroids[side] = Aabb{};
                const std::uint32_t b = side == 0 ? task.begin : mid;
                const std::uint32_t e = side == 0 ? mid : task.end;
                for (std::uint32_t i = b; i < e; ++i) {
                    childBox[side].grow(boxes[order[i]]);
                    childCentroids[side].grow(centroids[order[i]]);
                }
            }
        }

        const auto leftIndex = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back(BinaryNode{childBox[0], 0, 0, 0, 0});
        nodes.push_back(BinaryNode{childBox[1], 0, 0, 0, 0});
        nodes[task.node].left = leftIndex;
        nodes[task.node].right = leftIndex + 1;
        const Task right{leftIndex + 1, mid, task.end, task.depth + 1, childCentroids[1]};
        if (!(spawner && spawner->trySpawn(in, order, right, childBox[1]))) tasks.push_back(right);
        tasks.push_back({leftIndex, task.begin, mid, task.depth + 1, childCentroids[0]});
    }
}

} // namespace

BinaryTree buildBinnedSah(std::span<const Aabb> boxes, const BuilderSettings& settings) {
    BinaryTree tree;
    const std::size_t n = boxes.size();
    if (n == 0) return tree;
    std::vector<glm::vec3> centroids(n);
    Aabb rootBox;
    Aabb rootCentroids;
    for (std::size_t i = 0; i < n; ++i) {
        centroids[i] = boxes[i].centroid();
        rootBox.grow(boxes[i]);
        rootCentroids.grow(centroids[i]);
    }
    std::vector<std::uint32_t>& order = tree.primitiveOrder;
    order.resize(n);
    std::iota(order.begin(), order.end(), 0u);
    tree.nodes.reserve(2 * n / std::max<std::size_t>(1, static_cast<std::size_t>(settings.maxLeafTriangles) / 2) + 1);
    tree.nodes.push_back(BinaryNode{rootBox, 0, 0, 0, 0});

    const Inputs in{boxes, centroids, settings};
    const unsigned threads = settings.threads > 0 ? static_cast<unsigned>(settings.threads)
                                                  : std::max(1u, std::thread::hardware_concurrency());
    Spawner spawner{threads - 1, {}};
    buildSubtree(in, order, tree.nodes, Task{0u, 0u, static_cast<std::uint32_t>(n), 1, rootCentroids}, &spawner);
    spawner.merge(tree.nodes);
    return tree;
}

} // namespace eyesim::bvh
