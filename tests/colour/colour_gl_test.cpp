// glsl/shared/colour.h on the GPU (Mesa llvmpipe through EGL surfaceless): the uniform block's
// member offsets equal C++ offsetof, and es_applyCvd / es_colourPass / the sRGB curve give what
// the same header compiled as C++ and the double-precision CPU transform give.
#include <cstddef>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <gtest/gtest.h>

#include "colour_test_util.h"
#include "eye/colour_block.h"
#include "eye/colour_vision.h"
#include "gl/context.h"
#include "gl/shader.h"
#include "glsl/shared/colour.h"

namespace eyesim {
namespace {

using eye::CvdModel;
using eye::CvdType;

class ColourGpu : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        context_ = gl::createHeadlessContext(gl::Backend::EglSurfaceless).release();
        context_->makeCurrent();
        program_ = new gl::Program(gl::buildProgram({{GL_COMPUTE_SHADER, "tests/colour_probe.comp"}}));
    }
    static void TearDownTestSuite() {
        delete program_;
        program_ = nullptr;
        delete context_;
        context_ = nullptr;
    }
    void SetUp() override { context_->makeCurrent(); }

    struct Outputs {
        std::vector<glm::vec4> cvd, pass, encode, decode;
    };
    static Outputs run(const gpu::ColourBlock& block, const std::vector<glm::vec4>& inputs) {
        const std::size_t bytes = inputs.size() * sizeof(glm::vec4);
        gl::Buffer ubo = gl::makeBuffer(sizeof block, &block);
        gl::Buffer in = gl::makeBuffer(bytes, inputs.data());
        std::vector<gl::Buffer> out;
        for (int i = 0; i < 4; ++i) out.push_back(gl::makeBuffer(bytes, nullptr));
        glUseProgram(program_->id());
        glBindBufferBase(GL_UNIFORM_BUFFER, ES_BINDING_COLOUR, ubo.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
        for (GLuint i = 0; i < 4; ++i) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, i + 1, out[i].id());
        glDispatchCompute(static_cast<GLuint>((inputs.size() + 63) / 64), 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        Outputs o;
        std::vector<glm::vec4>* targets[] = {&o.cvd, &o.pass, &o.encode, &o.decode};
        for (int i = 0; i < 4; ++i) {
            targets[i]->resize(inputs.size());
            glGetNamedBufferSubData(out[static_cast<std::size_t>(i)].id(), 0, static_cast<GLsizeiptr>(bytes), targets[i]->data());
        }
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return o;
    }

    static gl::Context* context_;
    static gl::Program* program_;
};
gl::Context* ColourGpu::context_ = nullptr;
gl::Program* ColourGpu::program_ = nullptr;

TEST_F(ColourGpu, UniformBlockOffsetsEqualCpp) {
    const auto offset = [](const char* name) {
        const GLuint index = glGetProgramResourceIndex(program_->id(), GL_UNIFORM, name);
        EXPECT_NE(index, GL_INVALID_INDEX) << name;
        const GLenum property = GL_OFFSET;
        GLint value = -1;
        glGetProgramResourceiv(program_->id(), GL_UNIFORM, index, 1, &property, 1, nullptr, &value);
        return static_cast<std::size_t>(value);
    };
    EXPECT_EQ(offset("u_colour.m1Row0"), offsetof(gpu::ColourBlock, m1Row0));
    EXPECT_EQ(offset("u_colour.m1Row1"), offsetof(gpu::ColourBlock, m1Row1));
    EXPECT_EQ(offset("u_colour.m1Row2"), offsetof(gpu::ColourBlock, m1Row2));
    EXPECT_EQ(offset("u_colour.m2Row0"), offsetof(gpu::ColourBlock, m2Row0));
    EXPECT_EQ(offset("u_colour.m2Row1"), offsetof(gpu::ColourBlock, m2Row1));
    EXPECT_EQ(offset("u_colour.m2Row2"), offsetof(gpu::ColourBlock, m2Row2));
    EXPECT_EQ(offset("u_colour.sepNormal"), offsetof(gpu::ColourBlock, sepNormal));
    EXPECT_EQ(offset("u_colour.mode"), offsetof(gpu::ColourBlock, mode));
    EXPECT_EQ(offset("u_colour.params"), offsetof(gpu::ColourBlock, params));
    const GLuint block = glGetProgramResourceIndex(program_->id(), GL_UNIFORM_BLOCK, "ColourUniforms");
    ASSERT_NE(block, GL_INVALID_INDEX);
    const GLenum property = GL_BUFFER_DATA_SIZE;
    GLint size = 0;
    glGetProgramResourceiv(program_->id(), GL_UNIFORM_BLOCK, block, 1, &property, 1, nullptr, &size);
    EXPECT_EQ(static_cast<std::size_t>(size), sizeof(gpu::ColourBlock));
}

TEST_F(ColourGpu, SharedFunctionsAgreeWithCppAndTheCpuTransform) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> u(-0.1f, 1.5f);
    std::vector<glm::vec4> inputs;
    for (int i = 0; i < 256; ++i) inputs.emplace_back(u(rng), u(rng), u(rng), 0.0f);
    for (int i = 0; i <= 255; i += 15) inputs.emplace_back(static_cast<float>(i) / 255.0f); // greys

    struct Case { CvdType type; CvdModel model; double severity; double exposure; bool toneMap; bool linear; };
    const Case cases[] = {
        {CvdType::None, CvdModel::Auto, 1.0, 1.0, false, false},
        {CvdType::Protan, CvdModel::Machado, 0.55, 1.0, false, false},
        {CvdType::Deutan, CvdModel::Vienot, 1.0, 0.8, false, true},
        {CvdType::Protan, CvdModel::Brettel, 1.0, 1.0, true, false},
        {CvdType::Tritan, CvdModel::Auto, 0.7, 2.0, false, false},
        {CvdType::Achromat, CvdModel::Auto, 1.0, 1.0, true, true},
    };
    for (const Case& c : cases) {
        const eye::CvdTransform t = eye::makeCvdTransform(c.type, c.severity, c.model);
        const gpu::ColourBlock block = eye::packColourBlock(t, c.exposure, c.toneMap, c.linear);
        const Outputs o = run(block, inputs);
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            const glm::vec3 in(inputs[i]);
            SCOPED_TRACE(std::string(toString(c.type)) + " " + std::string(toString(c.model)) + " input " + std::to_string(i));
            EXPECT_TRUE(test::vecNear(glm::dvec3(o.cvd[i]), eye::applyCvd(t, glm::dvec3(in)), 5e-6));
            EXPECT_TRUE(test::vecNear(glm::dvec3(o.pass[i]), glm::dvec3(gpu::es_colourPass(block, in)), 1e-5));
            const glm::dvec3 unit = glm::clamp(glm::dvec3(in), 0.0, 1.0);
            EXPECT_TRUE(test::vecNear(glm::dvec3(o.encode[i]), test::srgbEncode(unit), 1e-5));
            EXPECT_TRUE(test::vecNear(glm::dvec3(o.decode[i]), test::srgbDecode(unit), 1e-5));
        }
    }
}

} // namespace
} // namespace eyesim
