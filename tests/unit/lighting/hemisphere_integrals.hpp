// Directional albedos for the BRDF tests: the integral over l of f(l, v)
// (n.l) for a view at theta, with the BRDF a black box. The lattice's points
// are mapped by several strategies, cosine-weighted directions and the GGX
// half vectors of each given alpha, combined with the balance heuristic.
// Deterministic. Shared by test_brdf.cpp and test_clearcoat.cpp.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

namespace xilight::lighting::test {

using glm::dvec3;
constexpr double pi = std::numbers::pi;

inline double reference_alpha(double roughness)
{
    return std::max(roughness * roughness, 1e-3);  // brdf.glsl's documented clamp
}

// GGX normal distribution (Trowbridge-Reitz).
inline double reference_d(double alpha, double n_dot_h)
{
    const double a2 = alpha * alpha;
    const double t = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (pi * t * t);
}

// ---------------------------------------------------------------------------
// Directions and sampling, all in the frame n = +z.

inline const dvec3 up(0.0, 0.0, 1.0);

inline dvec3 view_at(double theta_degrees)
{
    const double theta = theta_degrees * pi / 180.0;
    return {std::sin(theta), 0.0, std::cos(theta)};
}

// Cosine-weighted direction from (u1, u2) in [0, 1)^2: density (n.l) / pi.
inline dvec3 cosine_direction(double u1, double u2)
{
    const double r = std::sqrt(u1);
    const double phi = 2.0 * pi * u2;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1))};
}

// Half vector distributed as D(h) (n.h), the GGX distribution's own
// normalisation: (n.h)^2 = (1 - u1) / (1 + (alpha^2 - 1) u1).
inline dvec3 ggx_half_vector(double alpha, double u1, double u2)
{
    const double a2 = alpha * alpha;
    const double cos2 = (1.0 - u1) / (1.0 + (a2 - 1.0) * u1);
    const double cos_theta = std::sqrt(cos2);
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos2));
    const double phi = 2.0 * pi * u2;
    return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

inline dvec3 reflect_about(dvec3 v, dvec3 h)
{
    return 2.0 * glm::dot(v, h) * h - v;
}

// Density of l over the sphere when h is drawn from D (n.h) and l is v
// reflected about h.
inline double ggx_density(double alpha, dvec3 l, dvec3 v)
{
    const dvec3 sum = l + v;
    const double length = glm::length(sum);
    if (length <= 0.0) return 0.0;
    const dvec3 h = sum / length;
    if (h.z <= 0.0) return 0.0;
    return reference_d(alpha, h.z) * h.z / (4.0 * std::abs(glm::dot(v, h)));
}

// A rank-1 lattice of count points in [0, 1)^2, count a Fibonacci number and
// generator the one before it: (i / count, i generator / count mod 1), shifted
// by half a cell. Far more even than a square grid of the same size, which
// matters for lobes much narrower than one cell.
struct Lattice {
    int count;
    int generator;
};
constexpr Lattice lattice_4181{4181, 2584};
constexpr Lattice lattice_17711{17711, 10946};

// The directional albedo of `brdf(n, l, v)` (float vectors, as brdf.glsl takes them).
template <typename Brdf>
dvec3 directional_albedo(Brdf brdf, std::initializer_list<double> alphas, double theta_view, Lattice lattice = lattice_4181)
{
    const dvec3 v = view_at(theta_view);
    const glm::vec3 n_f(up);
    const glm::vec3 v_f(v);
    dvec3 sum(0.0);
    auto add = [&](dvec3 l) {
        if (l.z <= 0.0) return;
        double density = l.z / pi;
        for (const double alpha : alphas) density += ggx_density(alpha, l, v);
        const dvec3 f(brdf(n_f, glm::vec3(l), v_f));
        sum += f * (l.z / density);
    };
    for (int i = 0; i < lattice.count; ++i) {
        const double u1 = (i + 0.5) / lattice.count;
        const double x = (double(i) * lattice.generator + 0.5) / lattice.count;
        const double u2 = x - std::floor(x);
        add(cosine_direction(u1, u2));
        for (const double alpha : alphas) add(reflect_about(v, ggx_half_vector(alpha, u1, u2)));
    }
    return sum / double(lattice.count);
}

}  // namespace xilight::lighting::test
