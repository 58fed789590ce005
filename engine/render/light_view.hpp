// The shadow-casting light's views and projection, fitted to the scene.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace xilight::render {

class SceneOccluders;  // render/light_coverage.hpp

// The faces of a cube around the light, in the order of the shadow maps'
// layers; front looks along the light's axis. An area or spot light lights
// nothing behind it, so its cube has five faces (no back).
enum class CubeFace : std::uint32_t { front, right, left, up, down, back };
inline constexpr const char* cube_face_names[] = {"front", "right", "left", "up", "down", "back"};

struct LightView {
    // World -> view space (looking down -z) of each layer of the shadow maps:
    // for each eye, one map or the faces of a cube around it (CubeFace order),
    // or a directional light's cascades (render/cascades.hpp), the last the
    // whole scene's. A cascade's view is scaled across the axis by its zoom
    // (how much smaller than the whole scene's its square is), so that every
    // layer shares `proj`.
    std::vector<glm::mat4> views;
    // Where the maps look from: the light's position, or (the soft technique)
    // points spread over an area light's emitter, each with `faces` layers.
    // A directional light's one eye lies outside the scene.
    std::vector<glm::vec3> eyes;
    std::uint32_t faces = 1;  // layers per eye: 1, 5 or 6 cube faces, or the cascades
    glm::mat4 proj{1.0f};  // every layer's: view -> Vulkan clip space (y down, reversed depth: 1 at near, 0 at far)
    float near = 0.0f;     // depth range along each layer's axis
    float far = 1.0f;
    bool orthographic = false;
    std::uint32_t map_size = 1;  // texels per side of each layer
    // Size of one shadow-map texel in a layer's view units: at unit depth
    // (perspective) or anywhere (orthographic). These are world units except
    // in a zoomed cascade (world_texel_size).
    float texel_size = 0.0f;
    // The maps were kept without trying to prove that the light shadows
    // nothing: the scene has too many triangle pairs for the test
    // (lighting::ShadowCasting::unchecked).
    bool shadowing_unchecked = false;

    std::uint32_t layers() const { return static_cast<std::uint32_t>(views.size()); }
    bool cube() const { return faces > 1 && !orthographic; }
    bool cascaded() const { return faces > 1 && orthographic; }
    // A light that shadows nothing (lighting/shadow_casting.hpp), or any
    // light under phong, has no views and no eyes: no maps, no passes.
    bool has_maps() const { return !views.empty(); }
};

// Where the light's maps look: the emitter's normal (area lights), the spot's
// or sun's direction, or towards the scene's centre (point lights).
glm::vec3 light_axis(const scene::Scene& scene, const scene::Light& light);

// Orthographic for directional lights. Otherwise one perspective map from the
// light's position along its axis (the emitter's normal for area lights,
// towards the scene's centre for point lights), `map_size` texels across,
// whose frustum holds every vertex in front of the light, up to 80 degrees off
// the axis (and within a spot's cone): an occluder's shadow then lies inside
// it. When the light casts shadows outside that frustum as well
// (light_coverage.hpp: a lamp inside a room, an area light beside a wall that
// reaches its plane), a cube of faces around the light instead, 90 degrees
// and `map_size` / 2 texels across each, about as many texels in all.
// near is half the nearest depth of any triangle clipped to a layer's
// frustum, leaving out surfaces coplanar with the light (the Cornell box's
// ceiling around its emitter), which would squeeze the depth range to nothing
// (docs/robustness.md).
LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size);

// The same from each of `eyes` (points over an area light's emitter), all
// looking along the light's axis: one layout and one projection that hold
// what each eye needs, decided for the light's own position.
LightView fit_light_view(const scene::Scene& scene, const scene::Light& light, std::uint32_t map_size,
                         std::span<const glm::vec3> eyes);
// The same, with `occluders` (of `scene`) kept from one light to the next.
LightView fit_light_view(SceneOccluders& occluders, const scene::Light& light, std::uint32_t map_size,
                         std::span<const glm::vec3> eyes);

// The layer of the first eye's shadow maps whose frustum holds p (the cube
// face by p's largest coordinate in the light's frame; the first cascade
// that holds p two texels inside its border, else the whole scene's), none
// where no layer does: there nothing casts a shadow.
// shaders/shadow_test.glsl is the GPU's twin.
std::optional<std::uint32_t> shadow_layer(const LightView& view, glm::vec3 p);

// How much a layer's view is scaled across the light's axis: a cascade's
// zoom, 1 for every other layer.
float layer_zoom(const LightView& view, std::uint32_t layer);

// World size of one texel of the layer that tests p (the first layer where none does).
float world_texel_size(const LightView& view, glm::vec3 p);

}  // namespace xilight::render
