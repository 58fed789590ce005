#include "lighting/area_light.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace xilight::lighting {
namespace {

// The arithmetic is double: where the result is much smaller than the
// horizon edge's angle (grazing light), the edge terms cancel, and float
// sums lose ~1e-5 of the result (1.5e-5 measured for a point on a Cornell
// block side). Inputs and result stay float, like the shader's.
//
// p counts as on the emitter's plane when closer to it than this fraction of
// its distance to the farthest vertex: float coordinates only locate p and the
// vertices to ~1e-7 of that, so p placed on the plane (at a vertex, on an
// edge, at the centroid) may land that far off it.
constexpr double on_plane_tolerance = 1e-6;

// Right-hand-rule normal of a planar polygon times twice its area, summed over
// a fan from vertex 0. Differences of vertices (edges) keep the products small
// and accurate however far the polygon sits from the origin.
glm::dvec3 area_normal(std::span<const glm::dvec3> polygon)
{
    glm::dvec3 sum(0.0);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
        sum += glm::cross(polygon[i] - polygon[0], polygon[i + 1] - polygon[0]);
    return sum;
}

// Sutherland-Hodgman clip against the plane through p with normal n: keeps the
// part with n·(v - p) >= 0, removing only points strictly below the plane.
std::vector<glm::dvec3> clip_above_plane(std::span<const glm::dvec3> polygon, glm::dvec3 p, glm::dvec3 n)
{
    std::vector<glm::dvec3> kept;
    kept.reserve(polygon.size() + 1);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3 a = polygon[i];
        const glm::dvec3 b = polygon[(i + 1) % polygon.size()];
        const double height_a = glm::dot(n, a - p);
        const double height_b = glm::dot(n, b - p);
        if (height_a >= 0.0)
            kept.push_back(a);
        // Strictly opposite signs: the edge crosses the plane between a and b.
        if ((height_a > 0.0 && height_b < 0.0) || (height_a < 0.0 && height_b > 0.0))
            kept.push_back(a + (b - a) * (height_a / (height_a - height_b)));
    }
    return kept;
}

// One edge's term of Lambert's formula: the edge's angle seen from p times n
// dotted with the unit normal of the great-circle plane through the edge.
// cross(b - a, a - p) is that normal scaled by |a - p| |b - p| sin(angle);
// forming it from the edge vector avoids the cancellation of crossing two
// nearly parallel vectors when the edge looks short from p (this matters most
// in float), and atan2 keeps small and near-π angles accurate where acos does not.
double edge_term(glm::dvec3 a, glm::dvec3 b, glm::dvec3 p, glm::dvec3 n)
{
    const glm::dvec3 to_a = a - p;
    const glm::dvec3 to_b = b - p;
    const glm::dvec3 plane_normal = glm::cross(b - a, to_a);
    const double sine_scaled = glm::length(plane_normal);
    if (!(sine_scaled > 0.0))
        return 0.0;  // zero-length edge (e.g. a vertex repeated by clipping): no area
    const double angle = std::atan2(sine_scaled, glm::dot(to_a, to_b));
    return angle * glm::dot(n, plane_normal) / sine_scaled;
}

}  // namespace

float polygon_form_factor(std::span<const glm::vec3> polygon, glm::vec3 receiver, glm::vec3 receiver_normal)
{
    if (polygon.size() < 3)
        return 0.0f;
    const std::vector<glm::dvec3> vertices(polygon.begin(), polygon.end());
    const glm::dvec3 p(receiver);
    const glm::dvec3 n(receiver_normal);
    const glm::dvec3 emitter_normal = area_normal(vertices);
    const double twice_area = glm::length(emitter_normal);
    if (!(twice_area > 0.0))
        return 0.0f;

    // One-sided emitter: p must be strictly in front of its plane.
    double farthest = 0.0;
    for (const glm::dvec3& v : vertices)
        farthest = std::max(farthest, glm::length(v - p));
    const double height = glm::dot(emitter_normal / twice_area, p - vertices[0]);
    if (!(height > on_plane_tolerance * farthest))
        return 0.0f;

    const std::vector<glm::dvec3> visible = clip_above_plane(vertices, p, n);
    if (visible.size() < 3)
        return 0.0f;

    // Lambert (1760): ∫ n·ω dω over a spherical polygon = ½ Σ_edges angle_i (n · unit edge normal_i).
    double sum = 0.0;
    for (std::size_t i = 0; i < visible.size(); ++i)
        sum += edge_term(visible[i], visible[(i + 1) % visible.size()], p, n);
    const double cosine_weighted_solid_angle = 0.5 * sum;

    // Physical range [0, π] (π = the whole hemisphere); also maps NaN from
    // non-finite input to 0.
    if (!(cosine_weighted_solid_angle > 0.0))
        return 0.0f;
    return static_cast<float>(std::min(cosine_weighted_solid_angle, glm::pi<double>()));
}

float triangle_list_form_factor(std::span<const glm::vec3> triangles, glm::vec3 p, glm::vec3 n)
{
    if (triangles.size() % 3 != 0)
        throw std::invalid_argument("triangle_list_form_factor: vertex count is not a multiple of 3");
    float sum = 0.0f;
    for (std::size_t i = 0; i < triangles.size(); i += 3)
        sum += polygon_form_factor(triangles.subspan(i, 3), p, n);
    return sum;
}

double triangle_area(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return 0.5 * glm::length(glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a)));
}

double triangle_list_area(std::span<const glm::vec3> triangles) {
    double area = 0.0;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) area += triangle_area(triangles[t], triangles[t + 1], triangles[t + 2]);
    return area;
}

}  // namespace xilight::lighting
