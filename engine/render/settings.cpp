#include "render/settings.hpp"

namespace xilight::render {

std::string_view technique_name(Technique technique) {
    switch (technique) {
    case Technique::phong: return "phong";
    case Technique::hard: return "hard";
    case Technique::seed: return "seed";
    case Technique::soft: return "soft";
    case Technique::pcf: return "pcf";
    case Technique::pcss: return "pcss";
    }
    return "?";
}

std::optional<Technique> parse_technique(std::string_view name) {
    for (Technique t : {Technique::phong, Technique::hard, Technique::seed, Technique::soft, Technique::pcf,
                        Technique::pcss})
        if (technique_name(t) == name) return t;
    return std::nullopt;
}

std::string_view indirect_name(Indirect indirect) {
    switch (indirect) {
    case Indirect::probes: return "probes";
    case Indirect::constant: return "constant";
    case Indirect::none: return "none";
    }
    return "?";
}

std::optional<Indirect> parse_indirect(std::string_view name) {
    for (Indirect i : {Indirect::probes, Indirect::constant, Indirect::none})
        if (indirect_name(i) == name) return i;
    return std::nullopt;
}

}  // namespace xilight::render
