// Checks on whole built-in scenes: structural validity, finding meshes by name, measuring the
// x-height of printed text from a text mesh and its texture.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "scene/scene.h"

namespace eyesim::builtin_test {

using scene::Scene;

// Every mesh valid, every index into materials/textures in range, textures sized as they say
// (and no larger than 2048 on a side, for the GPU texture array), lights finite with rect edges
// whose cross product points the way the light shines, the eye pose non-degenerate.
inline void expectValidScene(const Scene& s) {
    SCOPED_TRACE("scene " + s.name);
    ASSERT_FALSE(s.meshes.empty());
    for (const scene::Mesh& m : s.meshes) {
        expectValidMesh(m);
        ASSERT_GE(m.material, 0) << m.name;
        ASSERT_LT(m.material, static_cast<int>(s.materials.size())) << m.name;
        const scene::Material& mat = s.materials[static_cast<std::size_t>(m.material)];
        if (mat.texture >= 0) {
            ASSERT_EQ(m.uvs.size(), m.positions.size()) << m.name << " is textured but has no UVs";
        }
    }
    for (const scene::Material& mat : s.materials) {
        ASSERT_LT(mat.texture, static_cast<int>(s.textures.size())) << mat.name;
        ASSERT_GE(mat.texture, -1) << mat.name;
    }
    for (const scene::Texture& t : s.textures) {
        ASSERT_GT(t.width, 0) << t.name;
        ASSERT_GT(t.height, 0) << t.name;
        ASSERT_LE(t.width, 2048) << t.name;
        ASSERT_LE(t.height, 2048) << t.name;
        ASSERT_EQ(t.rgba.size(), static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) * 4) << t.name;
    }
    for (const scene::Light& l : s.lights) {
        ASSERT_TRUE(isFinite(l.position) && isFinite(l.direction) && isFinite(l.color));
        ASSERT_NEAR(glm::length(l.direction), 1.0f, 1e-5f);
        ASSERT_GT(l.intensity, 0.0f);
        if (l.kind == scene::LightKind::Rect) {
            const glm::vec3 n = glm::cross(l.edgeU, l.edgeV);
            ASSERT_GT(glm::length(n), 0.0f);
            EXPECT_GT(glm::dot(glm::normalize(n), l.direction), 0.999f) << "rect light edges disagree with its direction";
        }
    }
    ASSERT_GT(glm::length(s.eye.lookAt - s.eye.position), 0.0f);
    ASSERT_LT(std::abs(glm::dot(glm::normalize(s.eye.up), glm::normalize(s.eye.lookAt - s.eye.position))), 0.99f);
    ASSERT_GT(s.fixationDistanceM, 0.0);
}

inline const scene::Mesh* findMesh(const Scene& s, std::string_view name) {
    for (const scene::Mesh& m : s.meshes) {
        if (m.name == name) {
            return &m;
        }
    }
    return nullptr;
}

// The mesh called `name`; throws (failing the test) if there is none.
inline const scene::Mesh& meshNamed(const Scene& s, std::string_view name) {
    const scene::Mesh* m = findMesh(s, name);
    if (m == nullptr) {
        throw std::runtime_error("scene " + s.name + " has no mesh \"" + std::string(name) + "\"");
    }
    return *m;
}

inline glm::dvec3 centroid(const scene::Mesh& m) {
    glm::dvec3 c(0.0);
    for (const glm::vec3& p : m.positions) {
        c += glm::dvec3(p);
    }
    return c / static_cast<double>(m.positions.size());
}

// Distance from the eye along its line of sight (the depth of `p` in eye space).
inline double depthAlongGaze(const Scene& s, const glm::dvec3& p) {
    const glm::dvec3 gaze = glm::normalize(glm::dvec3(s.eye.lookAt - s.eye.position));
    return glm::dot(p - glm::dvec3(s.eye.position), gaze);
}

inline double srgbToLinear(std::uint8_t v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The lower-case x-height of one printed line, in metres, measured from the scene alone: the
// line's quads (two triangles each) map texture rectangles (v = 0 at the texture's last row)
// onto the world; ink per texture row (1 − linear luminance, summed over the quad's columns) is
// added up over the line's quads; the x-height is the full width at half maximum of that
// profile, with the half-maximum crossings interpolated between rows. Ascenders, capitals and
// descenders lie outside it because they carry far less ink per row than the lower-case body.
inline std::optional<double> measureXHeightM(const scene::Mesh& line, const scene::Texture& texture,
                                             double* metresPerRowOut = nullptr) {
    std::vector<double> profile;
    double metresPerRow = 0.0;
    for (std::size_t q = 0; q + 6 <= line.indices.size(); q += 6) {
        glm::vec2 uvMin(1e9f), uvMax(-1e9f);
        std::uint32_t lowV = line.indices[q];
        std::uint32_t highV = line.indices[q];
        for (std::size_t k = q; k < q + 6; ++k) {
            const std::uint32_t i = line.indices[k];
            uvMin = glm::min(uvMin, line.uvs[i]);
            uvMax = glm::max(uvMax, line.uvs[i]);
            if (line.uvs[i].y < line.uvs[lowV].y || (line.uvs[i].y == line.uvs[lowV].y && line.uvs[i].x < line.uvs[lowV].x)) {
                lowV = i;
            }
            if (line.uvs[i].y > line.uvs[highV].y || (line.uvs[i].y == line.uvs[highV].y && line.uvs[i].x < line.uvs[highV].x)) {
                highV = i;
            }
        }
        // lowV / highV: the bottom-left and top-left corners; their distance is the quad height.
        const double rows = (static_cast<double>(uvMax.y) - uvMin.y) * texture.height;
        const double heightM = glm::length(glm::dvec3(line.positions[highV]) - glm::dvec3(line.positions[lowV]));
        metresPerRow = heightM / rows;
        const int top = static_cast<int>(std::lround((1.0 - uvMax.y) * texture.height));
        const int bottom = static_cast<int>(std::lround((1.0 - uvMin.y) * texture.height));
        const int left = static_cast<int>(std::lround(static_cast<double>(uvMin.x) * texture.width));
        const int right = static_cast<int>(std::lround(static_cast<double>(uvMax.x) * texture.width));
        if (top < 0 || bottom > texture.height || left < 0 || right > texture.width || bottom <= top) {
            return std::nullopt;
        }
        profile.resize(std::max(profile.size(), static_cast<std::size_t>(bottom - top)), 0.0);
        for (int r = top; r < bottom; ++r) {
            for (int c = left; c < right; ++c) {
                const std::size_t at = 4 * (static_cast<std::size_t>(r) * static_cast<std::size_t>(texture.width) +
                                            static_cast<std::size_t>(c));
                profile[static_cast<std::size_t>(r - top)] += 1.0 - srgbToLinear(texture.rgba[at]);
            }
        }
    }
    if (profile.empty()) {
        return std::nullopt;
    }
    const double peak = *std::max_element(profile.begin(), profile.end());
    if (!(peak > 0.0)) {
        return std::nullopt;
    }
    const double half = 0.5 * peak;
    std::size_t first = 0;
    while (profile[first] < half) {
        ++first;
    }
    std::size_t last = profile.size() - 1;
    while (profile[last] < half) {
        --last;
    }
    // Row k covers [k, k+1); interpolate where the profile crosses half between row centres.
    const double topEdge = first == 0 ? 0.0
                                      : static_cast<double>(first - 1) + 0.5 + (half - profile[first - 1]) / (profile[first] - profile[first - 1]);
    const double bottomEdge = last + 1 == profile.size()
                                  ? static_cast<double>(profile.size())
                                  : static_cast<double>(last) + 0.5 + (profile[last] - half) / (profile[last] - profile[last + 1]);
    if (metresPerRowOut != nullptr) {
        *metresPerRowOut = metresPerRow;
    }
    return (bottomEdge - topEdge) * metresPerRow;
}

} // namespace eyesim::builtin_test
