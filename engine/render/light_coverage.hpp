// Whether one shadow map can hold every shadow a light casts.
#pragma once

#include "gi/bvh.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace xilight::render {

// Receivers outside a shadow map's frustum count as lit. That is right
// wherever the light meets only one surface along each of its rays outside
// the frustum: every surface there is the first the light meets. The
// Cornell box's walls reach up to its light's plane, outside its map, with
// nothing behind them. Two rooms lit from beside their wall are another
// matter: rays near the light's plane cross the wall and light the room
// behind it. This traces the light's rays outside the frustum (view, a
// pyramid of half-angle atan(tan_half), surfaces closer than `coplanar` to
// the light's plane left out as the map leaves them out) and says whether
// any meets a second surface beyond its first. The directions are fixed, so
// the answer is deterministic; their spacing, about 0.8 degrees, is the
// thinnest wall, as seen from the light, that they are sure to find.
// The scene's triangles in one BVH for those rays, built on first use and
// kept for every light of the scene: a scene of millions of triangles builds
// it once, and only when some light needs it.
class SceneOccluders {
public:
    explicit SceneOccluders(const scene::Scene& scene) : scene_(scene) {}
    const scene::Scene& scene() const { return scene_; }
    const gi::Bvh& bvh();

private:
    const scene::Scene& scene_;
    std::optional<gi::Bvh> bvh_;
};

bool shadows_outside_frustum(SceneOccluders& occluders, const scene::Light& light, const glm::mat4& view,
                             float tan_half, float coplanar);

}  // namespace xilight::render
