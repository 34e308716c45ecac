// Casts lists of rays on the GPU (glsl/raycast.comp) against an uploaded scene and reads the hits
// back: the GPU side of the GPU-vs-Embree tests and of `eyesim bench`.
//
//   RayCaster caster;                          // compiles raycast.comp (a GL context must be current)
//   caster.setRays(rays);                      // uploads once
//   double s = caster.cast(buffers, RayQuery::Closest);   // glFinish-bounded seconds
//   std::vector<gpu::RayHit> hits = caster.hits();
// or simply caster.castClosest(buffers, rays) / caster.castAny(buffers, rays).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "gl/objects.h"
#include "gl/shader.h"
#include "glsl/shared/ray_layout.h"
#include "render/gpu_scene_buffers.h"

namespace eyesim::bench {

enum class RayQuery { Closest, Any };

struct RayCasterSettings {
    int localSize = 64;                       // workgroup width (ES_RAYCAST_LOCAL_SIZE), 1–1024
    std::size_t raysPerDispatch = 1u << 20;   // rays per dispatch (rounded down to a multiple of 256, at
                                              // least 256, at most what one buffer texture holds)
    gl::Defines defines;                      // extra #defines for raycast.comp (measuring variants)
};

class RayCaster {
public:
    explicit RayCaster(const RayCasterSettings& settings = {});

    // Uploads `rays` (replacing earlier ones) and sizes the hit buffer to match.
    void setRays(std::span<const gpu::Ray> rays);
    [[nodiscard]] std::size_t rayCount() const { return rayCount_; }

    // Casts every ray set by setRays against `scene`; returns the wall time from the first
    // dispatch to glFinish, in seconds.
    double cast(const render::GpuSceneBuffers& scene, RayQuery query);
    // The same against whatever buffers are bound at the ES_BINDING_* scene points now (tests
    // that bind hand-made, unvalidated buffers to check that traversal stays bounded).
    double castOnBoundScene(RayQuery query);

    // The hits of the last cast, one per ray. Any-hit: triangle = 0 when occluded, else ES_INVALID_INDEX.
    [[nodiscard]] std::vector<gpu::RayHit> hits() const;

    // setRays + cast + hits.
    std::vector<gpu::RayHit> castClosest(const render::GpuSceneBuffers& scene, std::span<const gpu::Ray> rays);
    // Whether each ray is occluded (any hit with tMin < t < tMax).
    std::vector<bool> castAny(const render::GpuSceneBuffers& scene, std::span<const gpu::Ray> rays);

private:
    RayCasterSettings settings_;
    gl::Program program_;
    gl::Buffer rays_;
    gl::Buffer hits_;
    gl::Texture rayTexels_;
    gl::Texture hitTexels_;
    std::size_t rayCount_ = 0;
    std::size_t raysPerDispatch_ = 0;
};

} // namespace eyesim::bench
