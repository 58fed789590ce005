// The scene as the renderer sees it: world-space triangles, Lambertian
// materials, one camera and the lights. Produced by load_gltf().
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::scene {

// Thrown for any file the loader cannot use; what() names the file and the problem.
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Vertex {
    glm::vec3 position;  // world space (node transforms applied)
    glm::vec3 normal;    // world space, unit length
};

struct Material {
    std::string name;
    glm::vec3 base_color{1.0f};  // linear RGB reflectance (glTF baseColorFactor.rgb)
    glm::vec3 emission{0.0f};    // linear radiance: emissiveFactor * KHR_materials_emissive_strength
    float metallic = 0.0f;       // glTF metallicFactor
    float roughness = 1.0f;      // glTF roughnessFactor
    bool double_sided = false;

    bool is_emissive() const { return emission != glm::vec3(0.0f); }
};

// One glTF primitive, triangles only, with its node transform baked in.
struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle, all < vertices.size()
    std::uint32_t material = 0;          // index into Scene::materials
};

struct Camera {
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, orthogonal to forward
    float yfov = 0.785398f;                // radians, vertical field of view
    float znear = 0.1f;
    float zfar = 1000.0f;                  // finite; derived from the bounds when glTF gives none
    bool is_default = false;               // true when the file has no camera and one was made
};

enum class LightType { area, point, spot, directional };

struct Light {
    std::string name;
    LightType type = LightType::point;
    glm::vec3 position{0.0f};                // point, spot; area: centroid
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // spot, directional: where light travels; area: emitting side normal
    // point/spot: intensity in W/sr (glTF "candela" read radiometrically);
    // directional: irradiance W/m^2 (glTF "lux"); area: radiance W/(sr m^2).
    glm::vec3 color{1.0f};
    float inner_cone = 0.0f;  // spot, radians
    float outer_cone = 0.785398f;
    // area only: world-space triangles of the emitter, three corners each,
    // wound counter-clockwise seen from the emitting side.
    std::vector<glm::vec3> triangles;
    bool is_default = false;  // true when the file has no light and one was made
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

struct Scene {
    std::filesystem::path source;
    std::vector<Material> materials;    // never empty (a default white one when the file has none)
    std::vector<Primitive> primitives;  // never empty
    Camera camera;
    std::vector<Light> lights;          // never empty; area lights first
    Bounds bounds;                      // of all primitives
    std::vector<std::string> warnings;  // things the loader fixed or ignored, one line each
};

// Reads a .gltf or .glb file. Throws SceneError naming the file and the problem.
Scene load_gltf(const std::filesystem::path& file);

// The same for a file's contents already in memory: `file` names it in
// messages, and its folder is where external buffers are looked up.
Scene load_gltf_from_memory(std::span<const unsigned char> bytes, const std::filesystem::path& file);

// Scenes larger than this many vertices (after node instancing) are refused:
// the renderer indexes them with 32 bits, and a small file that instances a
// mesh many times must fail rather than exhaust memory.
inline constexpr std::size_t max_scene_vertices = std::size_t(1) << 25;

// The largest world-space coordinate, light intensity and emissive strength a
// scene may hold. The renderer computes in single precision: squared
// distances, areas and radiance times area must stay below float's 3.4e38
// (1e39 rendered NaN).
inline constexpr double max_scene_value = 1e18;

}  // namespace xilight::scene
