#include "render/pinhole_view.h"

#include <cmath>

namespace eyesim::render {

glm::mat4 eyeToWorld(const scene::EyePose& pose) {
    glm::vec3 forward = pose.lookAt - pose.position;
    if (!(glm::dot(forward, forward) > 0.0f) || !std::isfinite(glm::dot(forward, forward)))
        forward = glm::vec3(0.0f, 0.0f, -1.0f);
    forward = glm::normalize(forward);
    glm::vec3 up = pose.up;
    glm::vec3 right = glm::cross(forward, up);
    if (!(glm::dot(right, right) > 1e-12f)) {
        up = std::abs(forward.y) < 0.999f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
        right = glm::cross(forward, up);
    }
    right = glm::normalize(right);
    const glm::vec3 trueUp = glm::cross(right, forward);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(right, 0.0f);
    m[1] = glm::vec4(trueUp, 0.0f);
    m[2] = glm::vec4(-forward, 0.0f);
    m[3] = glm::vec4(pose.position, 1.0f);
    return m;
}

glm::mat4 retinaProjection(const glm::vec4& retina, int widthPx, int heightPx, float nearM) {
    // Pixel coordinate u (0 at the left edge, widthPx at the right) of slope t_x = X / −Z:
    //   u = 0.5 + (t_x − retina.z) / retina.x,  NDC x = 2u / widthPx − 1,
    // so x_clip = NDC·w_clip with w_clip = −Z is linear in (X, Z): x_clip = a·X − b·Z.
    // The same holds for rows v (0 at the top) with retina.y < 0, NDC y = 2v / heightPx − 1.
    const float w = static_cast<float>(widthPx);
    const float h = static_cast<float>(heightPx);
    const float ax = 2.0f / (w * retina.x);
    const float bx = (2.0f / w) * (0.5f - retina.z / retina.x) - 1.0f;
    const float ay = 2.0f / (h * retina.y);
    const float by = (2.0f / h) * (0.5f - retina.w / retina.y) - 1.0f;
    glm::mat4 p(0.0f); // column-major: p[column][row]
    p[0][0] = ax;
    p[2][0] = -bx;
    p[1][1] = ay;
    p[2][1] = -by;
    p[3][2] = nearM; // z_clip = near, w_clip = −Z → depth = near / −Z
    p[2][3] = -1.0f;
    return p;
}

} // namespace eyesim::render
