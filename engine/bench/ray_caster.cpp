#include "bench/ray_caster.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "gl/shader.h"

namespace eyesim::bench {

RayCaster::RayCaster(const RayCasterSettings& settings) : settings_(settings) {
    if (settings_.localSize < 1 || settings_.localSize > 1024) {
        throw InputError("ray caster: workgroup width " + std::to_string(settings_.localSize) +
                         " is outside 1–1024");
    }
    // Chunks start at multiples of kRayAlignment rays, so every view's offset is a multiple of
    // 256 · 16 = 4096 bytes (GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT is at most 256 in practice), and
    // one chunk's rays (2 texels each) stay within GL_MAX_TEXTURE_BUFFER_SIZE texels.
    constexpr std::size_t kRayAlignment = 256;
    GLint maxTexels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    GLint offsetAlignment = 0;
    glGetIntegerv(GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT, &offsetAlignment);
    if (offsetAlignment > static_cast<GLint>(kRayAlignment * sizeof(gpu::RayHit))) {
        throw std::runtime_error("ray caster: GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT " + std::to_string(offsetAlignment) +
                                 " is larger than 4096 bytes");
    }
    const std::size_t maxRays = static_cast<std::size_t>(std::max(maxTexels, 0)) / (sizeof(gpu::Ray) / 16);
    std::size_t perDispatch = std::min(std::max<std::size_t>(settings_.raysPerDispatch, 1), maxRays);
    perDispatch = std::max(kRayAlignment, perDispatch / kRayAlignment * kRayAlignment);
    raysPerDispatch_ = perDispatch;
    gl::Defines defines = settings_.defines;
    defines.emplace_back("ES_RAYCAST_LOCAL_SIZE", std::to_string(settings_.localSize));
    program_ = gl::buildProgram({{GL_COMPUTE_SHADER, "raycast.comp"}}, defines);
}

void RayCaster::setRays(std::span<const gpu::Ray> rays) {
    rays_ = gl::makeBuffer(rays.size_bytes(), rays.data(), 0);
    hits_ = gl::makeBuffer(rays.size() * sizeof(gpu::RayHit), nullptr, 0);
    rayCount_ = rays.size();
    rayTexels_ = gl::makeTexture(GL_TEXTURE_BUFFER);
    hitTexels_ = gl::makeTexture(GL_TEXTURE_BUFFER);
}

double RayCaster::cast(const render::GpuSceneBuffers& scene, RayQuery query) {
    scene.bind();
    return castOnBoundScene(query);
}

double RayCaster::castOnBoundScene(RayQuery query) {
    glUseProgram(program_.id());
    glUniform1ui(1, query == RayQuery::Any ? ES_RAYCAST_ANY : ES_RAYCAST_CLOSEST);
    const auto localSize = static_cast<std::size_t>(settings_.localSize);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t first = 0; first < rayCount_; first += raysPerDispatch_) {
        const std::size_t count = std::min(raysPerDispatch_, rayCount_ - first);
        glTextureBufferRange(rayTexels_.id(), GL_RGBA32F, rays_.id(), static_cast<GLintptr>(first * sizeof(gpu::Ray)),
                             static_cast<GLsizeiptr>(count * sizeof(gpu::Ray)));
        glBindTextureUnit(ES_TEXTURE_UNIT_RAYS, rayTexels_.id());
        glTextureBufferRange(hitTexels_.id(), GL_RGBA32UI, hits_.id(), static_cast<GLintptr>(first * sizeof(gpu::RayHit)),
                             static_cast<GLsizeiptr>(count * sizeof(gpu::RayHit)));
        glBindImageTexture(ES_IMAGE_UNIT_HITS, hitTexels_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32UI);
        glUniform1ui(0, static_cast<GLuint>(count));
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

std::vector<gpu::RayHit> RayCaster::castClosest(const render::GpuSceneBuffers& scene, std::span<const gpu::Ray> rays) {
    setRays(rays);
    cast(scene, RayQuery::Closest);
    return hits();
}

std::vector<bool> RayCaster::castAny(const render::GpuSceneBuffers& scene, std::span<const gpu::Ray> rays) {
    setRays(rays);
    cast(scene, RayQuery::Any);
    std::vector<gpu::RayHit> raw = hits();
    std::vector<bool> occluded(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) occluded[i] = raw[i].triangle != ES_INVALID_INDEX;
    return occluded;
}

} // namespace eyesim::bench
