// The scene's triangles in one BVH, with what a ray needs to know about the
// surface it hits. Built once per scene: the capture traces the probes' rays
// in it, the hits' probe weights test visibility in it, and the frame's
// gather tests visibility against its triangles (gi/cell_bvhs.hpp).
#pragma once

#include "gi/bvh.hpp"
#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace xilight::gi {

// Indexed by Triangle::id.
struct SurfaceInfo {
    glm::vec3 normals[3];
    glm::vec3 albedo;    // diffuse reflectance, the textures' mean
    glm::vec3 emission;  // zero for the emitters the renderer adds as direct light
    bool double_sided;
};

struct SceneBvh {
    std::vector<Triangle> triangles;  // emitters lifted off the surfaces they lie in
    Bvh bvh;
    std::vector<SurfaceInfo> surfaces;
};

// `direct_lights[i]` is true for primitives whose emission the renderer adds
// as direct light (their emission is then left out, not counted twice).
SceneBvh build_scene_bvh(const scene::Scene& scene, const std::vector<bool>& direct_lights);

}  // namespace xilight::gi
