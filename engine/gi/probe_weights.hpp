// How much each of the eight probes around a point contributes to its
// irradiance: trilinear position, a smooth back-face term and Chebyshev
// visibility from the probe's depth moments, normalised (DDGI, Majercik et
// al. 2019). The GLSL twin is probe_irradiance_at() in shaders/probes.glsl,
// which the frame evaluates per pixel; here it is evaluated once per probe
// ray hit, since the hits do not move: every update then only fetches the
// eight probes' irradiance with fixed weights.
#pragma once

#include "gi/depth_moments.hpp"
#include "gi/probe_capture.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace xilight::gi {

// One point's probes, as the relight shader reads them (std430: four vec4).
struct ProbeWeights {
    std::array<std::uint32_t, 8> probes{};  // probe indices
    std::array<float, 8> weights{};         // summing to 1, or all 0 when no probe sees the point
};
static_assert(sizeof(ProbeWeights) == 64);

// p: the point, n: its normal, v: unit direction towards its viewer; `bias`
// in scene units (how far p is moved off its surface, mostly towards v).
ProbeWeights probe_weights(const ProbeCapture& capture, const DepthMoments& depth, glm::vec3 p, glm::vec3 n,
                           glm::vec3 v, float bias);

// For every probe ray: the weights at its hit, seen from its probe (zero for
// misses, back faces and probes that are switched off).
std::vector<ProbeWeights> hit_weights(const ProbeCapture& capture, const DepthMoments& depth, float bias);

// Bilinear filtering of the depth atlas as a sampler with clamped
// coordinates does it: the mean and mean square distance from `probe` towards d.
glm::vec2 sample_depth(const DepthMoments& depth, std::uint32_t probe, glm::vec3 d);

}  // namespace xilight::gi
