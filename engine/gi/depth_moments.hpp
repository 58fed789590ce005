// Each probe's distance to the surfaces around it, as the mean and mean
// square of the hit distance over a narrow lobe (cos^50) around every texel
// direction of an octahedral tile. Shading points farther from a probe than
// those moments allow are hidden from it (Chebyshev's inequality), which is
// what keeps light from leaking through walls. The geometry does not move, so
// this is computed once, with the capture.
#pragma once

#include "gi/probe_atlas.hpp"
#include "gi/probe_capture.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace xilight::gi {

inline constexpr float depth_lobe_exponent = 50.0f;

struct DepthMoments {
    AtlasLayout layout;
    std::vector<glm::vec2> texels;  // layout.width() x layout.height(), rows top to bottom, borders filled
};

DepthMoments depth_moments(const ProbeCapture& capture, std::uint32_t interior = 16);

}  // namespace xilight::gi
