#include "render/ray_caster.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "core/error.h"
#include "gl/shader.h"

namespace eyesim::render {

RayCaster::RayCaster(const RayCasterSettings& settings) : settings_(settings) {
    if (settings_.localSize < 1 || settings_.localSize > 1024) {
        throw InputError("ray caster: workgroup width " + std::to_string(settings_.localSize) +
                         " is outside 1–1024");
    }
    if (settings_.raysPerDispatch == 0) settings_.raysPerDispatch = 1;
    program_ = gl::buildProgram({{GL_COMPUTE_SHADER, "raycast.comp"}},
                                {{"ES_RAYCAST_LOCAL_SIZE", std::to_string(settings_.localSize)}});
}

void RayCaster::setRays(std::span<const gpu::Ray> rays) {
    rays_ = gl::makeBuffer(rays.size_bytes(), rays.data(), 0);
    hits_ = gl::makeBuffer(rays.size() * sizeof(gpu::RayHit), nullptr, 0);
    rayCount_ = rays.size();
}

double RayCaster::cast(const GpuSceneBuffers& scene, RayQuery query) {
    scene.bind();
    return castOnBoundScene(query);
}

double RayCaster::castOnBoundScene(RayQuery query) {
    glUseProgram(program_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_RAYS, rays_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_HITS, hits_.id());
    glUniform1ui(2, query == RayQuery::Any ? ES_RAYCAST_ANY : ES_RAYCAST_CLOSEST);
    const auto localSize = static_cast<std::size_t>(settings_.localSize);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t first = 0; first < rayCount_; first += settings_.raysPerDispatch) {
        const std::size_t count = std::min(settings_.raysPerDispatch, rayCount_ - first);
        glUniform1ui(0, static_cast<GLuint>(first));
        glUniform1ui(1, static_cast<GLuint>(count));
        glDispatchCompute(static_cast<GLuint>((count + localSize - 1) / localSize), 1, 1);
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT); // the hits are read back with glGetNamedBufferSubData
    glFinish();
    const auto stop = std::chrono::steady_clock::now();
    return std::chrono::duration<double>(stop - start).count();
}

std::vector<gpu::RayHit> RayCaster::hits() const {
    std::vector<gpu::RayHit> result(rayCount_);
    if (rayCount_ > 0) {
        glGetNamedBufferSubData(hits_.id(), 0, static_cast<GLsizeiptr>(result.size() * sizeof(gpu::RayHit)),
                                result.data());
    }
    return result;
}

std::vector<gpu::RayHit> RayCaster::castClosest(const GpuSceneBuffers& scene, std::span<const gpu::Ray> rays) {
    setRays(rays);
    cast(scene, RayQuery::Closest);
    return hits();
}

std::vector<bool> RayCaster::castAny(const GpuSceneBuffers& scene, std::span<const gpu::Ray> rays) {
    setRays(rays);
    cast(scene, RayQuery::Any);
    std::vector<gpu::RayHit> raw = hits();
    std::vector<bool> occluded(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) occluded[i] = raw[i].triangle != ES_INVALID_INDEX;
    return occluded;
}

} // namespace eyesim::render
