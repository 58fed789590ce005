#include "render/settings.hpp"

namespace xilight::render {

std::string_view technique_name(Technique technique) {
    switch (technique) {
    case Technique::phong: return "phong";
    case Technique::hard: return "hard";
    case Technique::seed: return "seed";
    }
    return "?";
}

std::optional<Technique> parse_technique(std::string_view name) {
    for (Technique t : {Technique::phong, Technique::hard, Technique::seed})
        if (technique_name(t) == name) return t;
    return std::nullopt;
}

}  // namespace xilight::render
