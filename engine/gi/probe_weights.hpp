// How much each probe around a point contributes to its irradiance:
// trilinear position and a smooth back-face term (DDGI, Majercik et al.
// 2019), but only for probes that the point sees, tested by a segment
// against the scene's triangles (not DDGI's Chebyshev test on depth moments,
// which lets light through walls thinner than the probe spacing). Where the
// probes the point sees carry little of the cell's weight (a point in a
// crease, between fins, beside probes switched off inside a solid, or beside
// a wall that stands close to a layer of probes), their normalised sum would
// jump from cell to cell: the pixels fade it into the visible probes of the
// ring of cells around, and only where those fail too into all eight. A hit
// needs no smoothness (128 of them make a probe's light): it takes the
// visible probes of its cell, else the eight heaviest visible ones of the
// ring, else all of its cell. The GLSL twin is probe_irradiance_at() in shaders/probes.glsl,
// which the frame evaluates at its gathered samples; here it is evaluated
// once per probe ray hit, since the hits do not move: every update then only
// fetches the probes' irradiance with fixed weights.
#pragma once

#include "gi/bvh.hpp"
#include "gi/probe_capture.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace xilight::gi {

// How much the visible probes' normalised sum counts, against the fallback's,
// when they carry `share` of the weight of the active probes. The GLSL twin
// is in shaders/probes.glsl.
inline float visible_share(float share) { return share >= 0.25f ? 1.0f : share / 0.25f; }

// One point's probes, as the relight shader reads them (std430: four vec4).
struct ProbeWeights {
    std::array<std::uint32_t, 8> probes{};  // probe indices
    std::array<float, 8> weights{};         // summing to 1, or all 0 when no probe sees the point
};
static_assert(sizeof(ProbeWeights) == 64);

// p: the point, n: its normal, v: unit direction towards its viewer, `reach`
// how far away the viewer is; `bias` in scene units (how far p is moved off
// its surface, mostly towards v).
ProbeWeights probe_weights(const ProbeCapture& capture, const Bvh& scene, glm::vec3 p, glm::vec3 n, glm::vec3 v,
                           float reach, float bias);

// For every probe ray: the weights at its hit, seen from its probe (zero for
// misses, back faces and probes that are switched off).
std::vector<ProbeWeights> hit_weights(const ProbeCapture& capture, const Bvh& scene, float bias);

}  // namespace xilight::gi
