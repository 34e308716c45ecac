// The trace pass shades with the scene's attributes read through buffer-texture views of their
// storage buffers (glsl/scene_buffers.glsl's es_load*: RGBA32F views for normals and uvs, RGBA32UI
// views decoded with uintBitsToFloat for triangle info, materials, lights and globals). For the
// built-in scenes — point, spot, directional and rect lights, textured, mirror and glass materials —
// every element read back through the views equals, byte for byte, the element uploaded (with the
// fields a scene may leave equal made distinct), and the
// views report the scene's element counts. A decoder that takes a field from the wrong texel or
// component, or a count from the wrong texel size, fails here.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glad/gl.h>

#include "gl/objects.h"
#include "gl/shader.h"
#include "render/gpu_scene.h"
#include "render/gpu_scene_buffers.h"
#include "render_test_util.h"
#include "scene/builtin.h"

namespace eyesim::test {
namespace {

template <typename T>
std::vector<T> readBack(const gl::Buffer& buffer, std::size_t count) {
    std::vector<T> out(count);
    if (count > 0) glGetNamedBufferSubData(buffer.id(), 0, static_cast<GLsizeiptr>(count * sizeof(T)), out.data());
    return out;
}

// The index of the first element whose bytes differ, or -1.
template <typename T>
long firstDifference(const std::vector<T>& a, const std::vector<T>& b) {
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0) return static_cast<long>(i);
    return a.size() == b.size() ? -1 : static_cast<long>(std::min(a.size(), b.size()));
}

class TexelViews : public ::testing::TestWithParam<std::string> {};

TEST_P(TexelViews, ReadBackEveryAttributeAsUploaded) {
    glContext();
    render::GpuScene gpu = render::buildGpuScene(scene::makeBuiltinScene(GetParam()));
    // Fields a scene may leave equal (a point light's cone cosines, the padding) made distinct, so
    // a decoder that swaps them cannot pass; none of them is an index the CPU validates.
    for (std::size_t i = 0; i < gpu.lights.size(); ++i) {
        gpu.lights[i].cosOuter = 0.125f + 0.01f * static_cast<float>(i);
        gpu.lights[i].cosInner = 0.625f + 0.01f * static_cast<float>(i);
        gpu.lights[i].pad0 = 1000u + static_cast<std::uint32_t>(i);
    }
    for (std::size_t i = 0; i < gpu.materials.size(); ++i) {
        gpu.materials[i].shininess = 3.0f + static_cast<float>(i);
        gpu.materials[i].ior = 1.25f + 0.01f * static_cast<float>(i);
    }
    for (std::size_t i = 0; i < gpu.triInfo.size(); ++i) gpu.triInfo[i].flags = 0xA5000000u + static_cast<std::uint32_t>(i);
    ASSERT_FALSE(gpu.materials.empty());
    ASSERT_FALSE(gpu.lights.empty());
    const render::GpuSceneBuffers buffers(gpu, GetParam());
    const gl::Program program = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/texel_view_probe.comp"}});

    const std::size_t triangles = gpu.triNormals.size();
    const gl::Buffer normals = gl::makeBuffer(triangles * sizeof(gpu::TriNormals), nullptr, 0);
    const gl::Buffer uvs = gl::makeBuffer(triangles * sizeof(gpu::TriUVs), nullptr, 0);
    const gl::Buffer info = gl::makeBuffer(triangles * sizeof(gpu::TriInfo), nullptr, 0);
    const gl::Buffer materials = gl::makeBuffer(gpu.materials.size() * sizeof(gpu::Material), nullptr, 0);
    const gl::Buffer lights = gl::makeBuffer(gpu.lights.size() * sizeof(gpu::Light), nullptr, 0);
    const gl::Buffer globals = gl::makeBuffer(sizeof(gpu::SceneGlobals) + 16, nullptr, 0);
    buffers.bind();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 14, normals.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 15, uvs.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 16, info.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 17, materials.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 18, lights.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 19, globals.id());
    glUseProgram(program.id());
    const std::size_t elements = std::max({triangles, gpu.materials.size(), gpu.lights.size(), std::size_t{1}});
    glDispatchCompute(static_cast<GLuint>((elements + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glFinish();

    EXPECT_EQ(firstDifference(readBack<gpu::TriNormals>(normals, triangles), gpu.triNormals), -1) << "normals";
    EXPECT_EQ(firstDifference(readBack<gpu::TriUVs>(uvs, triangles), gpu.triUVs), -1) << "uvs";
    EXPECT_EQ(firstDifference(readBack<gpu::TriInfo>(info, triangles), gpu.triInfo), -1) << "triangle info";
    EXPECT_EQ(firstDifference(readBack<gpu::Material>(materials, gpu.materials.size()), gpu.materials), -1) << "materials";
    EXPECT_EQ(firstDifference(readBack<gpu::Light>(lights, gpu.lights.size()), gpu.lights), -1) << "lights";
    struct GlobalsOut {
        gpu::SceneGlobals globals;
        glm::uvec4 counts;
    };
    const GlobalsOut out = readBack<GlobalsOut>(globals, 1)[0];
    EXPECT_EQ(std::memcmp(&out.globals, &gpu.globals, sizeof(gpu::SceneGlobals)), 0) << "globals";
    EXPECT_EQ(out.counts.x, triangles);
    EXPECT_EQ(out.counts.y, gpu.materials.size());
    EXPECT_EQ(out.counts.z, gpu.lights.size());
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, TexelViews,
                         ::testing::Values("cornell-box", "street", "night-street", "night-driving"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             std::string name = param.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

} // namespace
} // namespace eyesim::test
