// A convex polygon clipped by planes (Sutherland-Hodgman): what a triangle
// keeps of itself inside a frustum. The light's and the cascades' fits clip
// the scene's triangles to find the surfaces a frustum holds.
#pragma once

#include <glm/glm.hpp>

#include <array>

namespace xilight::render {

struct ConvexPolygon {
    // Each plane adds at most one corner: a triangle clipped by up to nine
    // planes (a frustum's six, then a cascade's slice) has at most 3 + 9.
    std::array<glm::vec3, 12> corners;
    int count = 0;
};

// Keeps the part where dot(plane, (x, y, z, 1)) >= 0.
inline ConvexPolygon clipped(const ConvexPolygon& in, glm::vec4 plane) {
    ConvexPolygon out;
    for (int i = 0; i < in.count; ++i) {
        const glm::vec3 a = in.corners[i], b = in.corners[(i + 1) % in.count];
        const float da = glm::dot(plane, glm::vec4(a, 1.0f)), db = glm::dot(plane, glm::vec4(b, 1.0f));
        if (da >= 0.0f) out.corners[out.count++] = a;
        if ((da >= 0.0f) != (db >= 0.0f)) out.corners[out.count++] = a + (b - a) * (da / (da - db));
    }
    return out;
}

}  // namespace xilight::render
