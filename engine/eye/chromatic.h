// Longitudinal chromatic aberration: Thibos, Ye, Zhang & Bradley 1992, "The chromatic eye"
// (Appl Opt 31:3594), difference form: the refractive error at λ2 when λ1 is in focus,
//   LCA(λ1→λ2) = q/(λ1 − c) − q/(λ2 − c),  q = 0.63346 D·µm, c = 0.2141 µm   (λ in µm),
// negative at short wavelengths (the eye is myopic for blue).
//
// Bands for rendering. Off (the default): one band, refractive error 0, RGB weight (1, 1, 1).
// On: each linear-RGB channel is rendered at the dominant wavelength of its sRGB primary (R 611 nm,
// G 549 nm, B 464 nm) with weight 1 in that channel, relative to the reference wavelength 555 nm
// (the photopic peak, taken as where the clinical refraction is in focus).
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace eyesim::eye {

inline constexpr double kLcaReferenceNm = 555.0;

[[nodiscard]] double chromaticDifferenceD(double lambda1Nm, double lambda2Nm);

struct LcaBand {
    double wavelengthNm = kLcaReferenceNm;
    double refractiveErrorD = 0.0; // Rx sign, added to R for this band (F_band = F − x·I)
    glm::dvec3 rgbWeight{1.0};     // weights of all bands sum to 1 per channel
};

[[nodiscard]] std::vector<LcaBand> lcaBands(bool enabled);

} // namespace eyesim::eye
