// Which settings each technique reads, as the viewer's panel offers them.
// The table is data: a new technique gets a row listing its knobs, and a new
// kind of knob a Knob value and its widget in panel_contents.cpp.
#pragma once

#include "render/settings.hpp"

#include <string_view>
#include <vector>

namespace xilight::view {

enum class Knob {
    samples,     // N, points on the hemisphere
    radius,      // r, the hemisphere's radius
    shadow_map,  // texels per side of each shadow map
    ambient,     // the constant ambient irradiance
};

struct TechniqueKnobs {
    render::Technique technique;
    std::vector<Knob> knobs;  // in the panel's order
};

// Every technique, in the order the panel lists them.
const std::vector<TechniqueKnobs>& technique_knobs();

// The knobs of one technique (none for a technique missing from the table).
const std::vector<Knob>& knobs_of(render::Technique technique);

}  // namespace xilight::view
