// A GpuScene on the GPU: one immutable shader storage buffer per attribute (docs/design.md, "Untrusted data") and the
// scene's textures in one GL_TEXTURE_2D_ARRAY (SRGB8_ALPHA8, mipmapped, trilinear), bound at the
// points of glsl/shared/scene_layout.h that glsl/scene_buffers.glsl declares.
//
// API (stable):
//   GpuSceneBuffers buffers(scene, "scene.json");   // validates, checks GL limits, uploads
//   buffers.bind();                                  // before a dispatch that #includes bvh_traverse.glsl
//   buffers.nodeCount(), buffers.triangleCount(), buffers.bytes()
// Needs a current GL context for its whole life (the GL objects are owned RAII handles).
#pragma once

#include <cstddef>
#include <string_view>

#include "render/gpu_scene.h"
#include "gl/objects.h"

namespace eyesim::render {

class GpuSceneBuffers {
public:
    // Validates `scene` (validateGpuScene: every index in range) and uploads it. Throws
    // InputError starting with `sceneName` and naming the buffer, its size and the limit when a
    // buffer exceeds GL_MAX_SHADER_STORAGE_BLOCK_SIZE (or `maxBufferBytes`, when that is positive
    // and smaller: a budget of one's own), or the texture array exceeds GL_MAX_TEXTURE_SIZE /
    // GL_MAX_ARRAY_TEXTURE_LAYERS. A scene without textures gets a 1×1 white layer, so the
    // sampler is always complete.
    explicit GpuSceneBuffers(const GpuScene& scene, std::string_view sceneName = "scene",
                             long long maxBufferBytes = 0);

    GpuSceneBuffers(GpuSceneBuffers&&) noexcept = default;
    GpuSceneBuffers& operator=(GpuSceneBuffers&&) noexcept = default;

    // Binds every buffer at its ES_BINDING_* point, the texture array at ES_TEXTURE_UNIT_SCENE
    // (and its RGBA8 view at ES_TEXTURE_UNIT_SCENE_UNORM), the node, four-wide node and vertex
    // buffers' texel views at ES_TEXTURE_UNIT_BVH_NODES / _BVH_WIDE_NODES / _TRI_VERTS, and the
    // shading attributes' at ES_TEXTURE_UNIT_TRI_NORMALS … _SCENE_GLOBALS.
    void bind() const;

    [[nodiscard]] std::size_t nodeCount() const { return nodeCount_; }
    [[nodiscard]] std::size_t triangleCount() const { return triangleCount_; }
    [[nodiscard]] std::size_t materialCount() const { return materialCount_; }
    [[nodiscard]] std::size_t lightCount() const { return lightCount_; }
    // Bytes uploaded: every buffer plus the texture array's level 0.
    [[nodiscard]] std::size_t bytes() const { return bytes_; }
    [[nodiscard]] GLuint textureArray() const { return textures_.id(); }

private:
    gl::Buffer nodes_;
    gl::Buffer wideNodes_;      // texel view only (no SSBO binding)
    gl::Buffer triVerts_;
    gl::Buffer triNormals_;
    gl::Buffer triUVs_;
    gl::Buffer triInfo_;
    gl::Buffer materials_;
    gl::Buffer lights_;
    gl::Buffer globals_;
    gl::Texture textures_;
    gl::Texture texturesUnorm_; // textures_ as GL_RGBA8 (glTextureView)
    gl::Texture nodeTexels_;    // nodes_ as an RGBA32F buffer texture
    gl::Texture wideNodeTexels_; // wideNodes_ as an RGBA32UI buffer texture
    gl::Texture triVertTexels_; // triVerts_ as an RGBA32F buffer texture
    // The shading attributes' views (glsl/scene_buffers.glsl's es_load*): RGBA32F for normals and
    // uvs, RGBA32UI for triangle info, materials, lights and globals.
    gl::Texture triNormalTexels_;
    gl::Texture triUVTexels_;
    gl::Texture triInfoTexels_;
    gl::Texture materialTexels_;
    gl::Texture lightTexels_;
    gl::Texture globalTexels_;
    std::size_t nodeCount_ = 0;
    std::size_t triangleCount_ = 0;
    std::size_t materialCount_ = 0;
    std::size_t lightCount_ = 0;
    std::size_t bytes_ = 0;
};

} // namespace eyesim::render
