// The scene as the renderer sees it: triangles in render space, glTF
// metallic-roughness materials and their textures, one camera and the
// lights. Produced by load_gltf().
//
// Render space is the file's world space moved by Scene::origin, so that a
// scene far from its file's origin (survey coordinates, a CAD assembly's
// offset) sits near zero, where single precision holds it: every position
// below is the file's world position minus the origin, composed in double
// precision. Directions and lengths are the same in both spaces.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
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

// Thrown when LoadOptions ask for a pose the file cannot give (an animation
// it does not have): a mistake of the request, not of the file.
class PoseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Vertex {
    glm::vec3 position;        // render space (node transforms applied, Scene::origin subtracted)
    glm::vec3 normal;          // world space, unit length
    glm::vec2 uv0{0.0f};       // TEXCOORD_0 (0, 0 when the file has none)
    glm::vec2 uv1{0.0f};       // TEXCOORD_1
    glm::vec4 color{1.0f};     // COLOR_0, linear RGBA (white when the file has none)
    glm::vec4 tangent{0.0f};   // world-space xyz, w: bitangent sign; all 0 when the file has no TANGENT
};

// A decoded image: 8-bit RGBA, rows top to bottom, as stored (sRGB-encoded
// for colour textures, linear for data such as normals).
struct Image {
    std::string name;  // "image 2 'logo'", for messages
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    glm::vec3 mean_linear_color{1.0f};  // its pixels' average, sRGB decoded: what the probes' rays see of it
};

// A glTF texture: an image and how it is sampled (glTF sampler enums; -1:
// unset, which means linear filtering with trilinear mipmaps).
struct Texture {
    std::uint32_t image = 0;  // index into Scene::images
    int mag_filter = -1, min_filter = -1;
    int wrap_s = 10497, wrap_t = 10497;  // REPEAT
};

// Where a material reads a texture: which one, with which texture coordinate
// set, and KHR_texture_transform's matrix (uv' = transform * (uv, 1)).
struct TextureRef {
    int texture = -1;  // index into Scene::textures; -1: none
    std::uint32_t texcoord = 0;  // 0 or 1
    glm::mat3 transform{1.0f};
    bool present() const { return texture >= 0; }
};

enum class AlphaMode { opaque, mask, blend };

// One of a material's textures with its glTF name, for loops and messages.
struct TextureSlot {
    const char* name;  // "baseColorTexture", ...
    const TextureRef* ref;
    bool srgb;  // glTF: a colour texture (base colour, emissive, sheen and specular colour) is sRGB-encoded
};

struct Material {
    std::string name;
    glm::vec3 base_color{1.0f};  // linear RGB reflectance (glTF baseColorFactor.rgb)
    float alpha = 1.0f;          // baseColorFactor.a
    glm::vec3 emission{0.0f};    // linear radiance: emissiveFactor * KHR_materials_emissive_strength
    float metallic = 0.0f;       // glTF metallicFactor
    float roughness = 1.0f;      // glTF roughnessFactor
    bool double_sided = false;
    AlphaMode alpha_mode = AlphaMode::opaque;
    float alpha_cutoff = 0.5f;   // MASK only
    float normal_scale = 1.0f;   // normalTexture.scale
    float occlusion_strength = 1.0f;
    // KHR_materials_unlit: the camera sees the base colour (times the vertex
    // colour and texture) as radiance, whatever lights it. Shadows, probes and
    // the gather still see a diffuse surface of that colour.
    bool unlit = false;
    // KHR_materials_clearcoat: a dielectric coat of this strength (0: none)
    // and roughness over the material (lighting/brdf.hpp's gltf_clearcoat_over),
    // times clearcoat_texture's R and clearcoat_roughness_texture's G. The
    // coat's normal is the geometry's, bent by clearcoat_normal_texture
    // (tangent space, its XY times clearcoat_normal_scale) when there is one.
    float clearcoat = 0.0f;
    float clearcoat_roughness = 0.0f;
    float clearcoat_normal_scale = 1.0f;
    // KHR_materials_sheen: a sheen layer of this colour (black: none) and
    // roughness over the material, under the coat (gltf_sheen_over), times
    // sheen_color_texture's RGB and sheen_roughness_texture's A.
    glm::vec3 sheen_color{0.0f};
    float sheen_roughness = 0.0f;
    // KHR_materials_ior and KHR_materials_specular: a dielectric's index of
    // refraction and the strength and colour of its specular reflection,
    // times specular_texture's A and specular_color_texture's RGB.
    float ior = 1.5f;
    float specular = 1.0f;
    glm::vec3 specular_color{1.0f};
    // A dielectric's reflectance at normal incidence, min(((ior - 1) /
    // (ior + 1))^2 specular_color, 1): exactly 0.04f for glTF's defaults.
    // The extension clamps after specular_color_texture's multiply, so the
    // shader is given the product unclamped.
    glm::vec3 unclamped_dielectric_f0() const {
        if (ior == 1.5f && specular_color == glm::vec3(1.0f)) return glm::vec3(0.04f);
        const float r = (ior - 1.0f) / (ior + 1.0f);
        return r * r * specular_color;
    }
    glm::vec3 dielectric_f0() const { return glm::min(unclamped_dielectric_f0(), glm::vec3(1.0f)); }
    TextureRef base_color_texture, metallic_roughness_texture, normal_texture, occlusion_texture, emissive_texture;
    TextureRef clearcoat_texture, clearcoat_roughness_texture, clearcoat_normal_texture;
    TextureRef sheen_color_texture, sheen_roughness_texture;
    TextureRef specular_texture, specular_color_texture;

    bool is_emissive() const { return emission != glm::vec3(0.0f); }
    bool has_sheen() const { return sheen_color != glm::vec3(0.0f); }
    // The textures, in the order of the shaders' texture slots (render/material_set.hpp).
    std::array<TextureSlot, 12> texture_slots() const {
        return {{{"baseColorTexture", &base_color_texture, true},
                 {"metallicRoughnessTexture", &metallic_roughness_texture, false},
                 {"normalTexture", &normal_texture, false},
                 {"occlusionTexture", &occlusion_texture, false},
                 {"emissiveTexture", &emissive_texture, true},
                 {"clearcoatTexture", &clearcoat_texture, false},
                 {"clearcoatRoughnessTexture", &clearcoat_roughness_texture, false},
                 {"sheenColorTexture", &sheen_color_texture, true},
                 {"sheenRoughnessTexture", &sheen_roughness_texture, false},
                 {"specularTexture", &specular_texture, false},
                 {"specularColorTexture", &specular_color_texture, true},
                 {"clearcoatNormalTexture", &clearcoat_normal_texture, false}}};
    }
    bool is_textured() const {
        for (const TextureSlot& slot : texture_slots()) {
            if (slot.ref->present()) return true;
        }
        return false;
    }
    // Rough, non-metallic and without a metallic-roughness texture: the exact
    // Lambertian reflection the thesis's scenes use, with no specular lobe.
    bool is_lambertian() const {
        return roughness == 1.0f && metallic == 0.0f && !metallic_roughness_texture.present() && clearcoat == 0.0f &&
               !has_sheen() && ior == 1.5f && specular == 1.0f && specular_color == glm::vec3(1.0f) &&
               !specular_texture.present() && !specular_color_texture.present();
    }
};

// One glTF primitive, triangles only, with its node transform baked in.
struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle, all < vertices.size()
    std::uint32_t material = 0;          // index into Scene::materials

    std::size_t triangle_count() const { return indices.size() / 3; }
    // Corner c (0 to 2) of triangle t, in index order.
    const Vertex& corner(std::size_t t, std::size_t c) const { return vertices[indices[3 * t + c]]; }
};

struct Camera {
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, orthogonal to forward
    float yfov = 0.785398f;                // radians, vertical field of view (perspective)
    // > 0: orthographic, every view ray parallel to `forward`, and this half
    // the view's height in scene units (glTF's ymag; the width follows the
    // image's aspect ratio); yfov is then unused.
    float ymag = 0.0f;
    float znear = 0.1f;
    float zfar = 1000.0f;                  // finite; derived from the bounds when glTF gives none
    bool is_default = false;               // true when the file has no camera and one was made
    std::string name;                      // the glTF camera's name, else its node's; empty for a default camera

    bool orthographic() const { return ymag > 0.0f; }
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
    // point, spot: the radius of the ball that emits (KHR_lights_punctual's
    // extras "radius", or --light-radius); 0: a point. The soft technique's
    // penumbrae follow it; the irradiance stays the point's.
    float radius = 0.0f;
    // area only: render-space triangles of the emitter, three corners each,
    // wound counter-clockwise seen from the emitting side.
    std::vector<glm::vec3> triangles;
    // area only: the primitive whose surface emits it (Scene::primitives);
    // none for an emitter that is not drawn.
    std::optional<std::size_t> emitter;
    bool is_default = false;  // true when the file has no light and one was made
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

// A glTF animation. xilight draws the scene at rest; `xilight info` lists them.
struct Animation {
    std::string name;           // "animation 0 'Walk'"
    std::size_t channels = 0;   // the node properties it moves
    double seconds = 0.0;       // its length: the latest key time of its samplers
};

// What the file holds beyond what is drawn, as the file says it, for
// `xilight info`.
struct FileContents {
    std::string version, generator;  // the asset's
    std::vector<std::string> extensions_used, extensions_required;
    std::vector<std::string> extensions_unread;  // those of extensions_used xilight does not read in full
    std::size_t nodes = 0, meshes = 0, skins = 0, morphed_primitives = 0;
    std::vector<Animation> animations;
};

// Which pose of its animations a file is loaded in.
struct PoseRequest {
    std::optional<double> seconds;  // none: at rest, as the nodes are stored
    std::string animation;          // a name or an index; empty: the first
};

struct LoadOptions {
    PoseRequest pose;
};

// The animation a scene was posed by.
struct Pose {
    int animation = 0;     // its index in the file (contents.animations)
    double seconds = 0.0;  // the time asked for; past the animation's end, it holds its last keys
};

struct Scene {
    std::filesystem::path source;
    FileContents contents;
    std::optional<Pose> pose;  // none: at rest
    std::vector<Material> materials;    // never empty (a default white one when the file has none)
    std::vector<Primitive> primitives;  // never empty
    Camera camera;                      // the first of `cameras`, or a default one
    std::vector<Camera> cameras;        // the file's cameras, perspective and orthographic, in the order of their nodes
    std::vector<Light> lights;          // never empty; area lights first
    std::vector<Image> images;          // those the materials' textures use (others are left empty)
    std::vector<Texture> textures;
    // The radiance of the sky that lights a scene which brings no lights of
    // its own (with the default sun); zero otherwise. --sky overrides it.
    glm::vec3 default_sky{0.0f};
    Bounds bounds;                      // of all primitives
    // Render space's origin in the file's world space (0 for a scene near its
    // file's origin; see render_origin in scene/render_space.hpp).
    glm::dvec3 origin{0.0};
    std::vector<std::string> warnings;  // things the loader fixed or ignored, one line each

    // A point of the file's world space (a command line's, say) in render space, and back.
    glm::vec3 to_render(const glm::dvec3& world) const { return glm::vec3(world - origin); }
    glm::dvec3 to_world(const glm::vec3& render) const { return glm::dvec3(render) + origin; }
};

// A material's colours averaged over its textures (the probes' rays see a
// surface at that resolution): the factor times the texture's mean, decoded
// from sRGB. Header-only, like the types: xilight::lighting uses them unlinked.
inline glm::vec3 mean_texture_color(const Scene& scene, const TextureRef& ref) {
    if (!ref.present()) return glm::vec3(1.0f);
    return scene.images.at(scene.textures.at(std::size_t(ref.texture)).image).mean_linear_color;
}
inline glm::vec3 mean_base_color(const Scene& scene, const Material& material) {
    return material.base_color * mean_texture_color(scene, material.base_color_texture);
}
inline glm::vec3 mean_emission(const Scene& scene, const Material& material) {
    return material.emission * mean_texture_color(scene, material.emissive_texture);
}

// Reads a .gltf or .glb file: skins and morph targets applied, in the pose
// `options` ask for (at rest by default). Throws SceneError naming the file
// and the problem, PoseError for an animation the file does not have.
Scene load_gltf(const std::filesystem::path& file, const LoadOptions& options = {});

// The same for a file's contents already in memory: `file` names it in
// messages, and its folder is where external buffers are looked up.
Scene load_gltf_from_memory(std::span<const unsigned char> bytes, const std::filesystem::path& file,
                            const LoadOptions& options = {});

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
