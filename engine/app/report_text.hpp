// How the reports of `render -v`, `--stats` and `info` write numbers, points
// and names: one spelling for each.
#pragma once

#include "scene/scene.hpp"
#include "view/render_command_line.hpp"

#include <glm/glm.hpp>

#include <cstdio>
#include <string>

namespace xilight::app {

// printf into a string (reports' lines are short).
inline std::string format(const char* pattern, auto... values) {
    char text[512];
    std::snprintf(text, sizeof text, pattern, values...);
    return text;
}

inline std::string triple(glm::vec3 v) { return format("%g, %g, %g", double(v.x), double(v.y), double(v.z)); }

// A render-space point in the file's world space, with the digits that read back as it.
inline std::string world_point(glm::vec3 v, glm::dvec3 origin) {
    return view::exact_world(v.x, origin.x) + ", " + view::exact_world(v.y, origin.y) + ", " +
           view::exact_world(v.z, origin.z);
}

inline const char* light_type_name(scene::LightType type) {
    switch (type) {
    case scene::LightType::area: return "area";
    case scene::LightType::point: return "point";
    case scene::LightType::spot: return "spot";
    case scene::LightType::directional: return "directional";
    }
    return "unknown";
}

}  // namespace xilight::app
