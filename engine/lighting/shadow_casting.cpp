#include "lighting/shadow_casting.hpp"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace xilight::lighting {
namespace {

// Which open sides of a plane a set of points reaches (bits), within a tolerance.
using Sides = unsigned;
constexpr Sides on_plane = 0, in_front = 1, behind = 2, both_sides = 3;

// A point of the light: (x, 1) a position, (d, 0) a direction towards a light at infinity.
using LightPoint = glm::vec4;

struct Triangle {
    std::array<glm::vec3, 3> corners;
    std::array<glm::vec3, 3> normals;  // the vertex normals
    glm::vec3 normal;                  // of its plane, unit
    float offset;                      // the plane is dot(normal, x) + offset = 0
    Sides light_sides = on_plane;      // where the light's points lie from its plane
    bool double_sided = false;
};

float signed_distance(const Triangle& t, LightPoint x) { return glm::dot(t.normal, glm::vec3(x)) + t.offset * x.w; }

Sides side(float distance, float tolerance) {
    return distance > tolerance ? in_front : distance < -tolerance ? behind : on_plane;
}

// Where b's corners lie from a's plane.
Sides corner_sides(const Triangle& a, const Triangle& b, float tolerance) {
    Sides sides = on_plane;
    for (const glm::vec3& c : b.corners) sides |= side(signed_distance(a, LightPoint(c, 1.0f)), tolerance);
    return sides;
}

std::vector<LightPoint> light_points(const scene::Light& light) {
    switch (light.type) {
    case scene::LightType::area: {
        std::vector<LightPoint> corners;
        for (const glm::vec3& c : light.triangles) corners.emplace_back(c, 1.0f);
        return corners;
    }
    case scene::LightType::directional: return {LightPoint(-glm::normalize(light.direction), 0.0f)};
    case scene::LightType::point:
    case scene::LightType::spot: break;
    }
    if (!(light.radius > 0.0f)) return {LightPoint(light.position, 1.0f)};
    // A ball: the corners of the cube around it, whose hull holds it.
    std::vector<LightPoint> corners;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 sign(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
        corners.emplace_back(light.position + light.radius * sign, 1.0f);
    }
    return corners;
}

// Whether any point of the light lies above the triangle's horizon, by its
// plane or by any pair of vertex normal and corner (the shading normal and
// point are their interpolations, so this bounds every point's).
bool faces_light(const Triangle& t, const std::vector<LightPoint>& light) {
    if (t.double_sided) return true;
    for (const LightPoint& l : light) {
        if (signed_distance(t, l) > 0.0f) return true;
        for (const glm::vec3& n : t.normals)
            for (const glm::vec3& c : t.corners)
                if (glm::dot(n, glm::vec3(l) - c * l.w) > 0.0f) return true;
    }
    return false;
}

}  // namespace

ShadowCasting shadow_casting(const scene::Scene& scene, const scene::Light& light) {
    const std::vector<LightPoint> points = light_points(light);
    const float tolerance = 1e-5f * glm::length(scene.bounds.extent());
    std::vector<Triangle> triangles;
    for (const scene::Primitive& prim : scene.primitives) {
        const bool double_sided = scene.materials.at(prim.material).double_sided;
        for (std::size_t i = 0; i < prim.triangle_count(); ++i) {
            Triangle t;
            for (std::size_t c = 0; c < 3; ++c) {
                const scene::Vertex& v = prim.corner(i, c);
                t.corners[c] = v.position;
                t.normals[c] = v.normal;
            }
            const glm::vec3 cross = glm::cross(t.corners[1] - t.corners[0], t.corners[2] - t.corners[0]);
            const float length = glm::length(cross);
            if (!(length > 0.0f)) continue;  // no area: it rasterizes nothing and blocks nothing
            t.normal = cross / length;
            t.offset = -glm::dot(t.normal, t.corners[0]);
            t.double_sided = double_sided;
            for (const LightPoint& l : points) {
                // A direction's distance is a cosine: its own tolerance.
                t.light_sides |= side(signed_distance(t, l), l.w == 0.0f ? 1e-6f : tolerance);
            }
            triangles.push_back(t);
        }
    }
    std::vector<const Triangle*> receivers;
    for (const Triangle& t : triangles)
        if (faces_light(t, points)) receivers.push_back(&t);
    if (std::uint64_t(receivers.size()) * triangles.size() > max_shadow_pair_tests) return ShadowCasting::unchecked;
    for (const Triangle& occluder : triangles) {
        for (const Triangle* receiver : receivers) {
            if (receiver == &occluder) continue;
            // The receiver and the light on one side of the occluder's plane.
            if ((occluder.light_sides | corner_sides(occluder, *receiver, tolerance)) != both_sides) continue;
            // The occluder and the light on opposite sides of the receiver's plane.
            const Sides occluder_sides = corner_sides(*receiver, occluder, tolerance);
            if (receiver->light_sides != both_sides && occluder_sides != both_sides &&
                (receiver->light_sides & occluder_sides) == 0) {
                continue;
            }
            return ShadowCasting::possible;
        }
    }
    return ShadowCasting::none;
}

}  // namespace xilight::lighting
