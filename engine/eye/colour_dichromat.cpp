// Dichromat projections in the Smith–Pokorny LMS space of eye/colour_lms.h, derived here from the
// LMS model and the anchor stimuli (nothing pasted from the published results; tests compare).
//   Brettel, Viénot & Mollon 1997, "Computerized simulation of color appearance for dichromats"
//     (JOSA A 14(10)), in the DaltonLens formulation (Simulator_Brettel1997, use_white_as_neutral):
//     neutral axis W = LMS(white); half-plane normals n_i = W × LMS(anchor_i) with anchors
//     475/575 nm (protan, deutan) and 485/660 nm (tritan) in Judd–Vos XYZ; separation-plane normal
//     n_sep = W × e_missing, anchors ordered so that anchor 1 lies on the + side of n_sep.
//   Viénot, Brettel & Mollon 1999, "Digital video colourmaps for checking the legibility of
//     displays by dichromats" (Color Res Appl 24(4)): one plane through black, blue and yellow
//     (protan, deutan) or through black, red and cyan (tritan), as in DaltonLens Simulator_Vienot1999.
//   Achromatopsia: Rec. 709 / IEC 61966-2-1 luminance Y = 0.2126 R + 0.7152 G + 0.0722 B.
#include <stdexcept>
#include <utility>

#include "eye/colour_lms.h"
#include "eye/colour_vision.h"

namespace eyesim::eye {
namespace {

int missingCone(CvdType type) {
    switch (type) {
    case CvdType::Protan: return 0;
    case CvdType::Deutan: return 1;
    case CvdType::Tritan: return 2;
    default: break;
    }
    throw std::invalid_argument("missingCone: only protan, deutan and tritan are dichromacies");
}

// Projection onto the plane through black with normal n, rebuilding the missing cone from the
// other two (DaltonLens plane_projection_matrix): row `cone` becomes −n_j / n_cone, j ≠ cone.
glm::dmat3 planeProjection(const glm::dvec3& n, int cone) {
    glm::dmat3 p(1.0);
    for (int j = 0; j < 3; ++j) {
        p[j][cone] = (j == cone) ? 0.0 : -n[j] / n[cone]; // glm: p[column][row]
    }
    return p;
}

glm::dmat3 toRgb(const glm::dmat3& lmsMatrix) {
    return lms::linearRgbFromLms() * lmsMatrix * lms::lmsFromLinearRgb();
}

} // namespace

BrettelParams brettelParams(CvdType type) {
    const int cone = missingCone(type);
    const glm::dmat3 lmsFromRgb = lms::lmsFromLinearRgb();
    const glm::dmat3 lmsFromXyz = lms::lmsFromXyzJuddVos();

    // Neutral axis: the LMS of RGB white.
    const glm::dvec3 neutral = lmsFromRgb * glm::dvec3(1.0);
    glm::dvec3 anchor1 = lmsFromXyz * (type == CvdType::Tritan ? lms::kXyz485nm : lms::kXyz475nm);
    glm::dvec3 anchor2 = lmsFromXyz * (type == CvdType::Tritan ? lms::kXyz660nm : lms::kXyz575nm);

    glm::dvec3 missingAxis(0.0);
    missingAxis[cone] = 1.0;
    const glm::dvec3 sepNormal = glm::cross(neutral, missingAxis);
    if (glm::dot(sepNormal, anchor1) < 0.0) {
        std::swap(anchor1, anchor2);
    }

    BrettelParams params;
    params.sepNormalLms = sepNormal;
    params.h1Lms = planeProjection(glm::cross(neutral, anchor1), cone);
    params.h2Lms = planeProjection(glm::cross(neutral, anchor2), cone);
    params.t1Rgb = toRgb(params.h1Lms);
    params.t2Rgb = toRgb(params.h2Lms);
    // n_sep_rgb = n_sepᵀ · LMS_from_linearRGB, so dot(rgb, n_sep_rgb) = dot(lms, n_sep).
    params.sepNormalRgb = glm::transpose(lmsFromRgb) * sepNormal;
    return params;
}

glm::dmat3 vienotMatrix(CvdType type) {
    const int cone = missingCone(type);
    const glm::dmat3 lmsFromRgb = lms::lmsFromLinearRgb();
    // The plane through black and two stimuli every dichromat of the kind sees unchanged.
    const glm::dvec3 normal = (type == CvdType::Tritan)
        ? glm::cross(lmsFromRgb * glm::dvec3(0, 1, 1), lmsFromRgb * glm::dvec3(1, 0, 0))  // cyan × red
        : glm::cross(lmsFromRgb * glm::dvec3(1, 1, 0), lmsFromRgb * glm::dvec3(0, 0, 1)); // yellow × blue
    return toRgb(planeProjection(normal, cone));
}

glm::dmat3 achromatMatrix() {
    constexpr double kR = 0.2126, kG = 0.7152, kB = 0.0722; // Rec. 709 Y row (IEC 61966-2-1)
    return lms::rowMajor(kR, kG, kB, kR, kG, kB, kR, kG, kB);
}

} // namespace eyesim::eye
