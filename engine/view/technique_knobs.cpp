#include "view/technique_knobs.hpp"

#include <algorithm>

namespace xilight::view {

const std::vector<TechniqueKnobs>& technique_knobs() {
    static const std::vector<TechniqueKnobs> table{
        {render::Technique::phong, {}},
        {render::Technique::hard, {Knob::shadow_map}},
        {render::Technique::seed, {Knob::samples, Knob::radius, Knob::shadow_map}},
        {render::Technique::soft, {Knob::shadow_map}},
        {render::Technique::pcf, {Knob::shadow_map}},
        {render::Technique::pcss, {Knob::shadow_map}},
    };
    return table;
}

const std::vector<Knob>& knobs_of(render::Technique technique) {
    static const std::vector<Knob> none;
    const auto& table = technique_knobs();
    const auto row = std::find_if(table.begin(), table.end(), [&](const TechniqueKnobs& t) { return t.technique == technique; });
    return row == table.end() ? none : row->knobs;
}

const std::vector<IndirectKnobs>& indirect_knobs() {
    static const std::vector<IndirectKnobs> table{
        {render::Indirect::probes, {Knob::probes, Knob::probe_rays, Knob::tolerance, Knob::sky}},
        {render::Indirect::constant, {Knob::ambient}},
        {render::Indirect::none, {}},
    };
    return table;
}

const std::vector<Knob>& knobs_of(render::Indirect indirect) {
    static const std::vector<Knob> none;
    const auto& table = indirect_knobs();
    const auto row = std::find_if(table.begin(), table.end(), [&](const IndirectKnobs& t) { return t.indirect == indirect; });
    return row == table.end() ? none : row->knobs;
}

}  // namespace xilight::view
