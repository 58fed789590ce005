#include "view/technique_knobs.hpp"

#include <algorithm>

namespace xilight::view {

const std::vector<TechniqueKnobs>& technique_knobs() {
    static const std::vector<TechniqueKnobs> table{
        {render::Technique::phong, {Knob::ambient}},
        {render::Technique::hard, {Knob::shadow_map, Knob::ambient}},
        {render::Technique::seed, {Knob::samples, Knob::radius, Knob::shadow_map, Knob::ambient}},
    };
    return table;
}

const std::vector<Knob>& knobs_of(render::Technique technique) {
    static const std::vector<Knob> none;
    const auto& table = technique_knobs();
    const auto row = std::find_if(table.begin(), table.end(), [&](const TechniqueKnobs& t) { return t.technique == technique; });
    return row == table.end() ? none : row->knobs;
}

}  // namespace xilight::view
