// Assembly helpers shared by the built-in scenes.
#include "scene/builtin_common.h"

#include <cmath>
#include <cstdint>
#include <utility>

#include "scene/primitives.h"

namespace eyesim::scene::builtin {

double subtendedSizeM(double arcmin, double distanceM) {
    return 2.0 * distanceM * std::tan(0.5 * arcmin * kRadPerArcmin);
}

Material diffuseMaterial(std::string name, const glm::vec3& albedo) {
    Material m;
    m.name = std::move(name);
    m.kind = MaterialKind::Diffuse;
    m.diffuse = albedo;
    return m;
}

Material unlitMaterial(std::string name, const glm::vec3& radiance) {
    Material m;
    m.name = std::move(name);
    m.kind = MaterialKind::Unlit;
    m.diffuse = glm::vec3(1.0f);
    m.emission = radiance;
    return m;
}

Scene makeSceneLookingAhead(std::string name, float eyeHeightM, double fixationM) {
    Scene scene;
    scene.name = std::move(name);
    const glm::vec3 eye{0.0f, eyeHeightM, 0.0f};
    scene.eye.position = eye;
    scene.eye.lookAt = eye + glm::vec3(0.0f, 0.0f, -static_cast<float>(fixationM));
    scene.eye.up = {0.0f, 1.0f, 0.0f};
    scene.fixationDistanceM = fixationM;
    return scene;
}

int addMaterial(Scene& scene, Material material) {
    scene.materials.push_back(std::move(material));
    return static_cast<int>(scene.materials.size() - 1);
}

void appendMesh(Mesh& into, const Mesh& from) {
    const auto base = static_cast<std::uint32_t>(into.positions.size());
    into.positions.insert(into.positions.end(), from.positions.begin(), from.positions.end());
    into.normals.insert(into.normals.end(), from.normals.begin(), from.normals.end());
    into.uvs.insert(into.uvs.end(), from.uvs.begin(), from.uvs.end());
    for (const std::uint32_t index : from.indices) {
        into.indices.push_back(base + index);
    }
}

void addMesh(Scene& scene, Mesh mesh, std::string name, int material) {
    mesh.name = std::move(name);
    mesh.material = material;
    scene.meshes.push_back(std::move(mesh));
}

glm::mat4 facingTransform(const glm::vec3& centre, const glm::vec3& normal, const glm::vec3& up) {
    const glm::vec3 z = glm::normalize(normal);
    glm::vec3 x = glm::cross(up, z);
    if (glm::length(x) < 1e-6f) { // `up` parallel to the normal: any perpendicular will do
        x = glm::cross(glm::vec3(1.0f, 0.0f, 0.0f), z);
        if (glm::length(x) < 1e-6f) {
            x = glm::cross(glm::vec3(0.0f, 0.0f, 1.0f), z);
        }
    }
    x = glm::normalize(x);
    const glm::vec3 y = glm::cross(z, x);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(x, 0.0f);
    m[1] = glm::vec4(y, 0.0f);
    m[2] = glm::vec4(z, 0.0f);
    m[3] = glm::vec4(centre, 1.0f);
    return m;
}

void addCeilingRectLight(Scene& scene, const glm::vec3& centre, float widthM, float depthM,
                         const glm::vec3& color, float radiance, const std::string& name) {
    Light light;
    light.kind = LightKind::Rect;
    light.position = centre + glm::vec3(-0.5f * widthM, 0.0f, -0.5f * depthM);
    // edgeU × edgeV = (w,0,0) × (0,0,d) = (0, −w·d, 0) points down, the side the light shines to.
    light.edgeU = glm::vec3(widthM, 0.0f, 0.0f);
    light.edgeV = glm::vec3(0.0f, 0.0f, depthM);
    light.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    light.color = color;
    light.intensity = radiance;
    scene.lights.push_back(light);

    const int fixture = addMaterial(scene, unlitMaterial(name + " fixture", color));
    const glm::mat4 faceDown = facingTransform(centre + glm::vec3(0.0f, 0.001f, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f),
                                               glm::vec3(0.0f, 0.0f, -1.0f));
    addMesh(scene, makePlane(widthM, depthM, faceDown), name + " fixture", fixture);
}

void addRoom(Scene& scene, const glm::vec3& min, const glm::vec3& max, const RoomMaterials& materials) {
    const glm::vec3 size = max - min;
    const glm::vec3 mid = 0.5f * (min + max);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const glm::vec3 north(0.0f, 0.0f, -1.0f);
    addMesh(scene, makePlane(size.x, size.z, facingTransform({mid.x, min.y, mid.z}, up, north)), "floor", materials.floor);
    addMesh(scene, makePlane(size.x, size.z, facingTransform({mid.x, max.y, mid.z}, -up, north)), "ceiling",
            materials.ceiling);
    addMesh(scene, makePlane(size.x, size.y, facingTransform({mid.x, mid.y, min.z}, {0, 0, 1}, up)), "wall -z",
            materials.walls);
    addMesh(scene, makePlane(size.x, size.y, facingTransform({mid.x, mid.y, max.z}, {0, 0, -1}, up)), "wall +z",
            materials.walls);
    addMesh(scene, makePlane(size.z, size.y, facingTransform({min.x, mid.y, mid.z}, {1, 0, 0}, up)), "wall -x",
            materials.walls);
    addMesh(scene, makePlane(size.z, size.y, facingTransform({max.x, mid.y, mid.z}, {-1, 0, 0}, up)), "wall +x",
            materials.walls);
}

} // namespace eyesim::scene::builtin
