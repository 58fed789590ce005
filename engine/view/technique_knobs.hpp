// Which settings each technique and each kind of indirect light reads, as
// the viewer's panel offers them. The tables are data: a new technique gets a
// row listing its knobs, and a new kind of knob a Knob value and its widget
// in panel_contents.cpp.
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
    probes,      // about how many probes
    probe_rays,  // rays per probe
    tolerance,   // when the probes' updates stop
    sky,         // the sky's radiance
};

struct TechniqueKnobs {
    render::Technique technique;
    std::vector<Knob> knobs;  // in the panel's order
};

// Every technique, in the order the panel lists them.
const std::vector<TechniqueKnobs>& technique_knobs();

// The knobs of one technique (none for a technique missing from the table).
const std::vector<Knob>& knobs_of(render::Technique technique);

struct IndirectKnobs {
    render::Indirect indirect;
    std::vector<Knob> knobs;
};

// Every kind of indirect light, in the order the panel lists them, and its knobs.
const std::vector<IndirectKnobs>& indirect_knobs();
const std::vector<Knob>& knobs_of(render::Indirect indirect);

}  // namespace xilight::view
