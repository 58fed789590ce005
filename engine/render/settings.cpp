#include "render/settings.hpp"

#include <algorithm>

namespace xilight::render {

std::span<const TechniqueName> technique_names() {
    static const TechniqueName table[] = {
        {Technique::phong, "phong", "not at all"},
        {Technique::hard, "hard", "a binary shadow-map test"},
        {Technique::seed, "seed", "the thesis's hemisphere-sampled shadow factor scaling ambient and diffuse"},
        {Technique::soft, "soft",
         "the light's visibility, by filtered maps from points spread over each area light (--light-samples)"},
        {Technique::pcf, "pcf", "hard's test averaged over a block of texels (--pcf-size)"},
        {Technique::pcss, "pcss", "percentage-closer soft shadows"},
    };
    return table;
}

std::string_view technique_name(Technique technique) {
    for (const TechniqueName& t : technique_names())
        if (t.technique == technique) return t.name;
    return "?";
}

std::optional<Technique> parse_technique(std::string_view name) {
    for (const TechniqueName& t : technique_names())
        if (t.name == name) return t.technique;
    return std::nullopt;
}

std::span<const IndirectName> indirect_names() {
    static const IndirectName table[] = {
        {Indirect::probes, "probes", "computed from the scene by a grid of irradiance probes, multi-bounce"},
        {Indirect::constant, "constant", "the thesis's constant ambient (--ambient)"},
        {Indirect::none, "none", "direct light only"},
    };
    return table;
}

std::string_view indirect_name(Indirect indirect) {
    for (const IndirectName& i : indirect_names())
        if (i.indirect == indirect) return i.name;
    return "?";
}

std::optional<Indirect> parse_indirect(std::string_view name) {
    for (const IndirectName& i : indirect_names())
        if (i.name == name) return i.indirect;
    return std::nullopt;
}

}  // namespace xilight::render
