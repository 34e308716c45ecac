// Every shader under glsl/ compiles and links on this driver, and the #include resolver's
// #line directives make compile errors name the right file and line.
#include <string>

#include <gtest/gtest.h>
#include <glad/gl.h>

#include "gl/shader.h"
#include "glsl/embedded.h"
#include "gl_test_util.h"

namespace eyesim::gl {
namespace {

bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
bool isTestInput(std::string_view path) { return path.substr(0, 6) == "tests/" && path != "tests/layout_probe.comp"; }

TEST(Shaders, EveryComputeShaderCompilesAndLinks) {
    test::glContext();
    int compiled = 0;
    for (std::string_view path : glsl::embeddedPaths()) {
        if (!endsWith(path, ".comp") || isTestInput(path)) continue;
        SCOPED_TRACE(std::string(path));
        EXPECT_NO_THROW({
            Program p = buildProgram({{GL_COMPUTE_SHADER, std::string(path)}});
            EXPECT_NE(p.id(), 0u);
        });
        ++compiled;
    }
    EXPECT_GE(compiled, 1);
}

TEST(Shaders, EveryVertexAndFragmentShaderCompilesWithItsPartner) {
    test::glContext();
    for (std::string_view path : glsl::embeddedPaths()) {
        if (!endsWith(path, ".frag") || isTestInput(path)) continue;
        SCOPED_TRACE(std::string(path));
        // A fragment shader links with the vertex shader of the same name, else fullscreen.vert.
        std::string vert = std::string(path.substr(0, path.size() - 5)) + ".vert";
        if (!glsl::embeddedFile(vert)) vert = "fullscreen.vert";
        EXPECT_NO_THROW(buildProgram({{GL_VERTEX_SHADER, vert}, {GL_FRAGMENT_SHADER, std::string(path)}}));
    }
}

TEST(Shaders, CompileErrorNamesTheIncludedFileAndLine) {
    test::glContext();
    try {
        buildProgram({{GL_COMPUTE_SHADER, "tests/broken_include.comp"}});
        FAIL() << "the broken shader compiled";
    } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("tests/broken.glsl:5"), std::string::npos) << msg;
    }
}

TEST(Shaders, AssemblerStartsWithVersionAndDefinesAndEmitsLineDirectives) {
    const std::string src = assembleShaderSource("tests/broken_include.comp", {{"ES_TEST_VALUE", "7"}});
    EXPECT_EQ(src.rfind("#version 450 core\n#define ES_TEST_VALUE 7\n", 0), 0u) << src.substr(0, 80);
    EXPECT_NE(src.find("#line 1 1\n"), std::string::npos);  // start of broken.glsl (file 1)
    EXPECT_NE(src.find("#line 4 0\n"), std::string::npos);  // back in the includer after line 3
}

TEST(Shaders, MissingIncludeAndCycleAreReported) {
    try {
        assembleShaderSource("tests/cycle_a.glsl");
        FAIL() << "include cycle not detected";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
    }
    try {
        assembleShaderSource("no/such/shader.comp");
        FAIL() << "missing file not detected";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no/such/shader.comp"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace eyesim::gl
