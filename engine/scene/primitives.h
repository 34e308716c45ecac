// Procedural primitives (metres, world space after `transform`), used by the scene file's
// "plane", "box", "sphere", "cylinder" entries and by the built-in scenes. Each returns a mesh
// with normals and UVs.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace eyesim::scene {

// A width × height rectangle in the local XY plane, centred at the origin, facing +Z;
// UV (0,0) at the bottom-left corner, (1,1) at the top-right.
Mesh makePlane(float width, float height, const glm::mat4& transform = glm::mat4(1.0f));
// An axis-aligned box of the given full size centred at the origin.
Mesh makeBox(const glm::vec3& size, const glm::mat4& transform = glm::mat4(1.0f));
// A UV sphere; `segments` around, `rings` pole to pole.
Mesh makeSphere(float radius, int segments = 48, int rings = 24, const glm::mat4& transform = glm::mat4(1.0f));
// A capped cylinder along local +Y, centred at the origin.
Mesh makeCylinder(float radius, float height, int segments = 48, const glm::mat4& transform = glm::mat4(1.0f));

} // namespace eyesim::scene
