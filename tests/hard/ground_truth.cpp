#include "ground_truth.hpp"

#include "scene/camera.hpp"

#include <array>
#include <cmath>

namespace xilight::hard {
namespace {

// Möller-Trumbore: the ray parameter of the hit, if the ray meets the triangle.
std::optional<double> intersect(glm::dvec3 origin, glm::dvec3 direction, glm::dvec3 a, glm::dvec3 edge1,
                                glm::dvec3 edge2) {
    const glm::dvec3 p = glm::cross(direction, edge2);
    const double det = glm::dot(edge1, p);
    if (det == 0.0) return std::nullopt;
    const double inverse = 1.0 / det;
    const glm::dvec3 to_origin = origin - a;
    const double u = glm::dot(to_origin, p) * inverse;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 q = glm::cross(to_origin, edge1);
    const double v = glm::dot(direction, q) * inverse;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    return glm::dot(edge2, q) * inverse;
}

struct LightFrame {
    bool directional = false;
    glm::dvec3 position{0.0}, travel{0.0};  // the light's position, or where its light travels
    render::LightView shadow;               // the shadow maps' layers
    double reach = 0.0;                     // longer than any segment across the scene

    // The view of the shadow-map layer that holds p (the nearest one's, outside all of them).
    glm::dmat4 view_at(glm::dvec3 p) const {
        return glm::dmat4(shadow.views[render::shadow_layer(shadow, glm::vec3(p)).value_or(0)]);
    }
    // The shadow map's axes in world space there (a cascade's view is zoomed: unit length again).
    glm::dvec3 right_at(glm::dvec3 p) const {
        const glm::dmat4 v = view_at(p);
        return glm::normalize(glm::dvec3(v[0][0], v[1][0], v[2][0]));
    }
    glm::dvec3 up_at(glm::dvec3 p) const {
        const glm::dmat4 v = view_at(p);
        return glm::normalize(glm::dvec3(v[0][1], v[1][1], v[2][1]));
    }
    double texel_at(glm::dvec3 p) const { return render::world_texel_size(shadow, glm::vec3(p)); }
    glm::dvec3 towards_light(glm::dvec3 p) const { return directional ? p - travel * reach : position; }

    // The point of the plane through p (normal n) that the shadow map sees
    // where it sees `beside`, a point at p's light depth: where the light's
    // ray through `beside` meets the plane. None when the ray runs along it.
    std::optional<glm::dvec3> on_plane(glm::dvec3 p, glm::dvec3 n, glm::dvec3 beside) const {
        const glm::dvec3 origin = directional ? beside : position;
        const glm::dvec3 ray = directional ? travel : beside - position;
        const double along = glm::dot(n, ray);
        if (std::abs(along) < 1e-12 * glm::length(ray)) return std::nullopt;
        return origin + ray * (glm::dot(n, p - origin) / along);
    }
};

LightFrame light_frame(const scene::Scene& scene, const render::LightView& light_view) {
    const scene::Light& light = scene.lights.front();
    LightFrame frame;
    frame.directional = light.type == scene::LightType::directional;
    frame.position = light.position;
    frame.travel = glm::normalize(glm::dvec3(light.direction));
    frame.shadow = light_view;
    frame.reach = 4.0 * glm::length(glm::dvec3(scene.bounds.extent())) + glm::length(frame.position) + 1.0;
    return frame;
}

// Texels across the light's view at which visibility is probed around a point.
constexpr std::array<double, 8> probe_texels{0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 8.0, 16.0};

// Whether `p` (on a receiver with normal n) sees the light, and how near, in
// texels across the light's view, visibility changes. The probes lie on the
// receiver's plane, where the shadow map's neighbouring texels see it: at
// grazing incidence they spread far along the receiver.
std::pair<bool, float> visibility_and_edge(const RayCaster& caster, const LightFrame& light, glm::dvec3 p,
                                           glm::dvec3 n, std::size_t receiver) {
    const bool lit = !caster.occluded(p, light.towards_light(p), receiver);
    const double texel = light.texel_at(p);
    const glm::dvec3 right = light.right_at(p), up = light.up_at(p);
    const glm::dvec3 offsets[] = {right, -right, up, -up};
    for (double texels : probe_texels) {
        for (const glm::dvec3& offset : offsets) {
            const auto probe = light.on_plane(p, n, p + offset * (texels * texel));
            if (!probe || !caster.occluded(*probe, light.towards_light(*probe), receiver) != lit) {
                return {lit, float(texels)};
            }
        }
    }
    return {lit, std::numeric_limits<float>::infinity()};
}

}  // namespace

RayCaster::RayCaster(const scene::Scene& scene) {
    for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
        const scene::Primitive& primitive = scene.primitives[p];
        const bool double_sided = scene.materials.at(primitive.material).double_sided;
        for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
            const glm::dvec3 a = primitive.vertices[primitive.indices[i]].position;
            const glm::dvec3 b = primitive.vertices[primitive.indices[i + 1]].position;
            const glm::dvec3 c = primitive.vertices[primitive.indices[i + 2]].position;
            triangles_.push_back({a, b - a, c - a, p, i, double_sided});
        }
    }
}

std::optional<RayCaster::Hit> RayCaster::camera_hit(glm::dvec3 origin, glm::dvec3 direction) const {
    std::optional<Hit> nearest;
    for (const Triangle& t : triangles_) {
        if (!t.double_sided && glm::dot(glm::cross(t.edge1, t.edge2), direction) >= 0.0) continue;  // culled
        const auto distance = intersect(origin, direction, t.a, t.edge1, t.edge2);
        if (distance && *distance > 0.0 && (!nearest || *distance < nearest->distance)) {
            // The hit's offset from the first corner in the edges' basis.
            const glm::dvec3 offset = origin + *distance * direction - t.a;
            const double e11 = glm::dot(t.edge1, t.edge1), e12 = glm::dot(t.edge1, t.edge2), e22 = glm::dot(t.edge2, t.edge2);
            const double o1 = glm::dot(offset, t.edge1), o2 = glm::dot(offset, t.edge2);
            const double det = e11 * e22 - e12 * e12;
            const glm::dvec2 weights((e22 * o1 - e12 * o2) / det, (e11 * o2 - e12 * o1) / det);
            nearest = Hit{*distance, t.primitive, glm::normalize(glm::cross(t.edge1, t.edge2)), t.first_index, weights};
        }
    }
    return nearest;
}

bool RayCaster::occluded(glm::dvec3 from, glm::dvec3 to, std::size_t skip) const {
    const glm::dvec3 segment = to - from;
    for (const Triangle& t : triangles_) {
        if (t.primitive == skip) continue;
        const auto along = intersect(from, segment, t.a, t.edge1, t.edge2);
        if (along && *along > 1e-9 && *along < 1.0 - 1e-9) return true;
    }
    return false;
}

glm::dvec3 camera_ray(const scene::Scene& scene, glm::uvec2 size, double x, double y) {
    const double aspect = double(size.x) / double(size.y);
    const glm::dmat4 to_world = glm::inverse(glm::dmat4(scene::projection_matrix(scene.camera, float(aspect))) *
                                             glm::dmat4(scene::view_matrix(scene.camera)));
    const glm::dvec2 ndc(2.0 * x / size.x - 1.0, 2.0 * y / size.y - 1.0);
    const glm::dvec4 far = to_world * glm::dvec4(ndc, 1.0, 1.0);
    return glm::normalize(glm::dvec3(far) / far.w - glm::dvec3(scene.camera.position));
}

std::vector<PixelTruth> compute_ground_truth(const scene::Scene& scene, glm::uvec2 size,
                                             const render::LightView& light_view,
                                             const render::FrameResult& phong_without_ambient) {
    const RayCaster caster(scene);
    const LightFrame light = light_frame(scene, light_view);
    const glm::dvec3 eye = scene.camera.position;
    auto ray_through = [&](double x, double y) { return camera_ray(scene, size, x, y); };

    std::vector<PixelTruth> truth(std::size_t(size.x) * size.y);
    for (std::uint32_t y = 0; y < size.y; ++y) {
        for (std::uint32_t x = 0; x < size.x; ++x) {
            PixelTruth& pixel = truth[std::size_t(y) * size.x + x];
            const glm::dvec3 direction = ray_through(x + 0.5, y + 0.5);
            const auto hit = caster.camera_hit(eye, direction);
            if (!hit) continue;
            pixel.primitive = hit->primitive;
            pixel.position = eye + direction * hit->distance;
            pixel.kind = PixelKind::receiver;
            for (const glm::dvec2 corner : {glm::dvec2(0.1, 0.1), glm::dvec2(0.9, 0.1), glm::dvec2(0.1, 0.9),
                                            glm::dvec2(0.9, 0.9)}) {
                const auto seen = caster.camera_hit(eye, ray_through(x + corner.x, y + corner.y));
                if (!seen || seen->primitive != hit->primitive) pixel.kind = PixelKind::silhouette;
            }
            const glm::vec3 emission = scene.materials.at(scene.primitives[hit->primitive].material).emission;
            if (pixel.kind == PixelKind::receiver && rgb(phong_without_ambient, &pixel - truth.data()) == emission) {
                pixel.kind = PixelKind::no_direct_light;
            }
            if (pixel.kind != PixelKind::receiver) continue;
            const auto [lit, edge] =
                visibility_and_edge(caster, light, eye + direction * hit->distance, hit->normal, hit->primitive);
            pixel.lit = lit;
            pixel.edge_texels = edge;
        }
    }
    return truth;
}

}  // namespace xilight::hard
