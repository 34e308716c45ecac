#include "render/gpu_scene_buffers.h"

#include <algorithm>
#include <array>
#include <vector>

#include "render/gpu_bytes.h"
#include "bvh/validate.h"
#include "core/error.h"
#include "gl/state.h"
#include "glsl/shared/pass_layout.h"

namespace eyesim::render {
namespace {

// GL_MAX_SHADER_STORAGE_BLOCK_SIZE is a 64-bit query (128 MiB on llvmpipe, 2 GiB+ on GPUs).
long long maxShaderStorageBlockBytes() {
    GLint64 value = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &value);
    return static_cast<long long>(value);
}

int glInteger(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

template <typename T>
gl::Buffer uploadArray(const std::vector<T>& items, std::size_t& total) {
    const std::size_t bytes = items.size() * sizeof(T);
    total += bytes;
    // No GL_DYNAMIC_STORAGE_BIT: the scene is immutable once uploaded.
    return gl::makeBuffer(bytes, items.empty() ? nullptr : items.data(), 0);
}

// The texture array: SRGB8_ALPHA8 with a full mip chain (trilinear minification), repeat wrapping
// is done in the shader through Material::uvTransform, so the sampler clamps at layer edges.
gl::Texture uploadTextures(const TextureArray& textures, std::string_view sceneName, std::size_t& total) {
    static constexpr std::array<std::uint8_t, 4> kWhite = {255, 255, 255, 255};
    const bool empty = textures.layers <= 0 || textures.width <= 0 || textures.height <= 0;
    const int width = empty ? 1 : textures.width;
    const int height = empty ? 1 : textures.height;
    const int layers = empty ? 1 : textures.layers;
    const std::size_t bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u *
                              static_cast<std::size_t>(layers);
    if (!empty && textures.rgba.size() != bytes) {
        throw InputError(std::string(sceneName) + ": the texture array holds " + std::to_string(textures.rgba.size()) +
                         " bytes, expected " + std::to_string(bytes) + " for " + std::to_string(width) + "x" +
                         std::to_string(height) + "x" + std::to_string(layers) + " RGBA8 texels");
    }
    const int maxSize = glInteger(GL_MAX_TEXTURE_SIZE);
    const int maxLayers = glInteger(GL_MAX_ARRAY_TEXTURE_LAYERS);
    if (width > maxSize || height > maxSize) {
        throw InputError(std::string(sceneName) + ": texture layers of " + std::to_string(width) + "x" +
                         std::to_string(height) + " texels exceed this GL's GL_MAX_TEXTURE_SIZE of " +
                         std::to_string(maxSize));
    }
    if (layers > maxLayers) {
        throw InputError(std::string(sceneName) + ": " + std::to_string(layers) +
                         " texture layers exceed this GL's GL_MAX_ARRAY_TEXTURE_LAYERS of " + std::to_string(maxLayers));
    }
    int levels = 1;
    while ((std::max(width, height) >> levels) > 0) ++levels;

    gl::Texture texture = gl::makeTexture(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(texture.id(), levels, GL_SRGB8_ALPHA8, width, height, layers);
    const gl::StateScope state; // the unpack alignment below is put back
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(texture.id(), 0, 0, 0, 0, width, height, layers, GL_RGBA, GL_UNSIGNED_BYTE,
                        empty ? kWhite.data() : textures.rgba.data());
    glGenerateTextureMipmap(texture.id());
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    total += bytes;
    return texture;
}

// `buffer` (of `elements` std430 structs, `texelsPerElement` 16-byte texels each) viewed as a
// buffer texture of `format` (RGBA32F, or RGBA32UI for the packed wide nodes and the structs that
// mix floats and integers), so traversal and shading can fetch a node, a triangle or a material
// in whole vec4s.
gl::Texture texelView(const gl::Buffer& buffer, std::size_t elements, std::size_t texelsPerElement,
                      std::string_view sceneName, std::string_view bufferName, GLenum format = GL_RGBA32F) {
    const long long texels = static_cast<long long>(elements * texelsPerElement);
    const long long maxTexels = glInteger(GL_MAX_TEXTURE_BUFFER_SIZE);
    if (texels > maxTexels) {
        throw InputError(std::string(sceneName) + ": the " + std::string(bufferName) + " buffer needs " +
                         std::to_string(texels) + " 16-byte texels, over this GL's GL_MAX_TEXTURE_BUFFER_SIZE of " +
                         std::to_string(maxTexels));
    }
    gl::Texture texture = gl::makeTexture(GL_TEXTURE_BUFFER);
    // An empty attribute's buffer is gl::makeBuffer's 16-byte placeholder: one texel, which is
    // less than one element, so the shader counts zero elements.
    glTextureBufferRange(texture.id(), format, buffer.id(), 0, static_cast<GLsizeiptr>(std::max(texels, 1LL) * 16));
    return texture;
}

// A GL_RGBA8 view of the SRGB8_ALPHA8 texture array (same texels, no decode), so the trace pass
// can decode full-resolution texels exactly (shading.glsl's es_srgbDecode8).
gl::Texture unormView(GLuint srgbArray) {
    GLint levels = 0;
    GLint layers = 0;
    glGetTextureParameteriv(srgbArray, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    glGetTextureLevelParameteriv(srgbArray, 0, GL_TEXTURE_DEPTH, &layers);
    GLuint id = 0;
    glGenTextures(1, &id);
    glTextureView(id, GL_TEXTURE_2D_ARRAY, srgbArray, GL_RGBA8, 0, static_cast<GLuint>(std::max(levels, 1)), 0,
                  static_cast<GLuint>(std::max(layers, 1)));
    gl::Texture view(id);
    glTextureParameteri(view.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(view.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return view;
}

} // namespace

GpuSceneBuffers::GpuSceneBuffers(const GpuScene& scene, std::string_view sceneName, long long maxBufferBytes) {
    long long limit = maxShaderStorageBlockBytes();
    if (maxBufferBytes > 0) limit = std::min(limit, maxBufferBytes);
    try {
        validateGpuScene(scene);
        checkGpuBudget(scene, static_cast<std::size_t>(std::max(limit, 0LL)));
    } catch (const InputError& e) {
        throw InputError(std::string(sceneName) + ": " + e.what());
    }
    std::size_t total = 0;
    nodes_ = uploadArray(scene.bvh.nodes, total);
    wideNodes_ = uploadArray(scene.wideNodes, total);
    triVerts_ = uploadArray(scene.bvh.triVerts, total);
    triNormals_ = uploadArray(scene.triNormals, total);
    triUVs_ = uploadArray(scene.triUVs, total);
    triInfo_ = uploadArray(scene.triInfo, total);
    materials_ = uploadArray(scene.materials, total);
    lights_ = uploadArray(scene.lights, total);
    const std::vector<gpu::SceneGlobals> globals = {scene.globals};
    globals_ = uploadArray(globals, total);
    textures_ = uploadTextures(scene.textures, sceneName, total);
    texturesUnorm_ = unormView(textures_.id());
    nodeTexels_ = texelView(nodes_, scene.bvh.nodes.size(), sizeof(gpu::BvhNode) / 16, sceneName, "bvh_nodes");
    wideNodeTexels_ = texelView(wideNodes_, scene.wideNodes.size(), sizeof(gpu::BvhQuantNode) / 16, sceneName, "bvh_wide_nodes",
                                GL_RGBA32UI);
    triVertTexels_ = texelView(triVerts_, scene.bvh.triVerts.size(), sizeof(gpu::TriVerts) / 16, sceneName, "tri_verts");
    triNormalTexels_ = texelView(triNormals_, scene.triNormals.size(), sizeof(gpu::TriNormals) / 16, sceneName, "tri_normals");
    triUVTexels_ = texelView(triUVs_, scene.triUVs.size(), sizeof(gpu::TriUVs) / 16, sceneName, "tri_uvs");
    triInfoTexels_ = texelView(triInfo_, scene.triInfo.size(), sizeof(gpu::TriInfo) / 16, sceneName, "tri_info", GL_RGBA32UI);
    materialTexels_ = texelView(materials_, scene.materials.size(), sizeof(gpu::Material) / 16, sceneName, "materials", GL_RGBA32UI);
    lightTexels_ = texelView(lights_, scene.lights.size(), sizeof(gpu::Light) / 16, sceneName, "lights", GL_RGBA32UI);
    globalTexels_ = texelView(globals_, 1, sizeof(gpu::SceneGlobals) / 16, sceneName, "globals", GL_RGBA32UI);
    nodeCount_ = scene.bvh.nodes.size();
    triangleCount_ = scene.bvh.triVerts.size();
    materialCount_ = scene.materials.size();
    lightCount_ = scene.lights.size();
    bytes_ = total;
    gl::checkErrors("scene upload");
}

void GpuSceneBuffers::bind() const {
    // An empty attribute has a 16-byte placeholder buffer (gl::makeBuffer): bound with size 0 in
    // the shader's eyes, because .length() of a 48-byte struct array over 16 bytes is 0.
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_BVH_NODES, nodes_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_TRI_VERTS, triVerts_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_TRI_NORMALS, triNormals_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_TRI_UVS, triUVs_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_TRI_INFO, triInfo_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_MATERIALS, materials_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_LIGHTS, lights_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ES_BINDING_SCENE_GLOBALS, globals_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_SCENE, textures_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_SCENE_UNORM, texturesUnorm_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_BVH_NODES, nodeTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_BVH_WIDE_NODES, wideNodeTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_TRI_VERTS, triVertTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_TRI_NORMALS, triNormalTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_TRI_UVS, triUVTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_TRI_INFO, triInfoTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_MATERIALS, materialTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_LIGHTS, lightTexels_.id());
    glBindTextureUnit(ES_TEXTURE_UNIT_SCENE_GLOBALS, globalTexels_.id());
}

} // namespace eyesim::render
