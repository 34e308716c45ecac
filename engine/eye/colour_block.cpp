#include "eye/colour_block.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "core/error.h"

namespace eyesim::eye {
namespace {

// Row `row` of a glm (column-major) matrix, as vec4(xyz, 0).
glm::vec4 matrixRow(const glm::dmat3& m, int row) {
    return glm::vec4(static_cast<float>(m[0][row]), static_cast<float>(m[1][row]),
                     static_cast<float>(m[2][row]), 0.0f);
}

} // namespace

gpu::ColourBlock packColourBlock(const CvdTransform& transform, double exposure, bool toneMap,
                                 bool linearOutput) {
    if (!std::isfinite(exposure) || exposure <= 0.0) {
        std::array<char, 32> text{};
        const auto end = std::to_chars(text.data(), text.data() + text.size(), exposure).ptr;
        throw InputError("exposure: " + std::string(text.data(), end) + " is not a finite number > 0");
    }
    gpu::ColourBlock block{};
    block.m1Row0 = matrixRow(transform.matrix1, 0);
    block.m1Row1 = matrixRow(transform.matrix1, 1);
    block.m1Row2 = matrixRow(transform.matrix1, 2);
    block.m2Row0 = matrixRow(transform.matrix2, 0);
    block.m2Row1 = matrixRow(transform.matrix2, 1);
    block.m2Row2 = matrixRow(transform.matrix2, 2);
    block.sepNormal = glm::vec4(glm::vec3(transform.sepNormalRgb), 0.0f);
    std::uint32_t cvdMode = ES_CVD_IDENTITY;
    if (transform.kind == CvdTransformKind::SingleMatrix) cvdMode = ES_CVD_MATRIX;
    if (transform.kind == CvdTransformKind::HalfPlanes) cvdMode = ES_CVD_HALF_PLANES;
    block.mode = glm::uvec4(cvdMode, toneMap ? ES_TONEMAP_ACES : ES_TONEMAP_NONE,
                            linearOutput ? ES_OUTPUT_LINEAR : ES_OUTPUT_SRGB, 0u);
    block.params = glm::vec4(static_cast<float>(exposure), static_cast<float>(transform.severity), 0.0f, 0.0f);
    return block;
}

} // namespace eyesim::eye
