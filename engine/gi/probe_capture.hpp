// The one-time capture of what every probe sees: from each probe, rays in
// fixed directions to the first surface, with that surface's position,
// normal, reflectance and emission. Every update of the indirect light
// relights these hits (shadow maps for direct light, the probes themselves for
// the bounces before), so nothing is traced again while the geometry stays.
// Probes inside geometry are moved out where they can be, or switched off, and
// probes with no surface within their cell are switched off (they would never
// be interpolated).
#pragma once

#include "gi/probe_grid.hpp"
#include "gi/scene_bvh.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace xilight::gi {

// One ray's first hit, as the relight shader reads it (std430: four vec4).
struct ProbeRayHit {
    glm::vec4 position;  // xyz: the hit point; w: its distance, or -1 when the ray left the scene
    glm::vec4 normal;    // xyz: shading normal on the side the ray came from; w: 1, or 0 for a single-sided back face
    glm::vec4 albedo;    // rgb: diffuse reflectance
    glm::vec4 emission;  // rgb: emitted radiance that is not already a direct light
};
static_assert(sizeof(ProbeRayHit) == 64);

struct ProbeCapture {
    ProbeGrid grid;
    std::vector<glm::vec3> directions;  // the rays' directions, the same for every probe
    std::vector<glm::vec4> probes;      // xyz: position after relocation; w: 1 active, 0 switched off
    std::vector<ProbeRayHit> hits;      // probe-major: probes x directions
    float max_distance = 0.0f;          // hit distances beyond this count as this far
    std::uint32_t active = 0;
    std::uint32_t relocated = 0;
};

ProbeCapture capture_probes(const SceneBvh& scene, const ProbeGrid& grid, std::uint32_t rays);

}  // namespace xilight::gi
