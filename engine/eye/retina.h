// The retina grid (paper §3): equal squares on the retina plane C (z = +d_i), mapped 1:1 onto the
// framebuffer, described by the chief-ray slope per pixel. From a horizontal field of view, or the
// paper's retina distance d_i and diagonal r (fov_diag = 2·atan(r / 2d_i)).
#pragma once

#include <glm/glm.hpp>

namespace eyesim::eye {

inline constexpr double kEmsleyRetinaDistanceMm = 16.67; // Emsley reduced eye, nodal point to retina

struct RetinaGrid {
    int widthPx = 640;
    int heightPx = 480;
    double slopePerPixel = 0.0;                      // chief-ray slope step per pixel (tan per pixel)
    double retinaDistanceMm = kEmsleyRetinaDistanceMm; // d_i (pixel pitch on C = slope·d_i)

    [[nodiscard]] double horizontalFovDeg() const;
    [[nodiscard]] double diagonalFovDeg() const;
    [[nodiscard]] double arcminPerPixel() const;      // the centre pixel's angular size
    [[nodiscard]] double pixelPitchMm() const { return slopePerPixel * retinaDistanceMm; }
};

// Horizontal FOV (degrees, 0 < fov < 180); retina distance d_i for the pitch report.
[[nodiscard]] RetinaGrid retinaFromFov(int widthPx, int heightPx, double horizontalFovDeg,
                                       double retinaDistanceMm = kEmsleyRetinaDistanceMm);
// The paper's pair: d_i and the grid's diagonal r on C (both mm).
[[nodiscard]] RetinaGrid retinaFromPaper(int widthPx, int heightPx, double retinaDistanceMm, double retinaDiagonalMm);

// EyeBlock.retina: (slope per pixel along image x, along image y (negative: image y runs down),
// slope of the top-left pixel centre x, y). See es_chiefSlope.
[[nodiscard]] glm::vec4 retinaBlockVector(const RetinaGrid& grid);

} // namespace eyesim::eye
