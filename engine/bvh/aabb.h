// Axis-aligned bounding boxes for the BVH builders: an empty box is inverted (min = +inf,
// max = −inf), so growing it by any point or box gives that point or box.
#pragma once

#include <limits>

#include <glm/glm.hpp>

namespace eyesim::bvh {

struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    void grow(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void grow(const Aabb& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    [[nodiscard]] bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    [[nodiscard]] glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : max - min; }
    [[nodiscard]] glm::vec3 centroid() const { return 0.5f * (min + max); }
    // Surface area (the SAH's probability measure, MacDonald & Booth 1990); 0 for an empty box.
    [[nodiscard]] float area() const {
        const glm::vec3 e = extent();
        return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
};

} // namespace eyesim::bvh
