// Independent references for the form factor tests: direct numerical
// integration over the emitter and textbook closed forms, all in double.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace xilight::lighting::test {

// ∫ max(0, n·ω) dω over the parallelogram corner + u·edge_u + v·edge_v
// (u, v in [0, 1]), written as an area integral cosθ_r cosθ_e / d² dA and
// evaluated with the midpoint rule on a cells x cells grid. The emitter emits
// towards cross(edge_u, edge_v). The error is O((cell size / distance)²)
// where the integrand is smooth; the horizon kink adds the same order.
inline double cosine_weighted_parallelogram(glm::dvec3 corner, glm::dvec3 edge_u, glm::dvec3 edge_v,
                                            glm::dvec3 p, glm::dvec3 n, int cells)
{
    const glm::dvec3 area_normal = glm::cross(edge_u, edge_v);
    const double cell_area = glm::length(area_normal) / (double(cells) * cells);
    const glm::dvec3 emitter_normal = glm::normalize(area_normal);
    double sum = 0.0;
    for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
            const glm::dvec3 q = corner + (i + 0.5) / cells * edge_u + (j + 0.5) / cells * edge_v;
            const glm::dvec3 d = q - p;
            const double distance_squared = glm::dot(d, d);
            const double cos_receiver = std::max(0.0, glm::dot(n, d));
            const double cos_emitter = std::max(0.0, -glm::dot(emitter_normal, d));
            // (n·d / |d|) (-N·d / |d|) / |d|²
            sum += cos_receiver * cos_emitter / (distance_squared * distance_squared);
        }
    }
    return sum * cell_area;
}

// Differential area facing a parallel rectangle of sides a x b at height h,
// its normal through one corner of the rectangle (Howell's catalogue of
// configuration factors, C-11): π times the form factor
//   F = 1/(2π) [X/√(1+X²) atan(Y/√(1+X²)) + Y/√(1+Y²) atan(X/√(1+Y²))],  X = a/h, Y = b/h.
inline double cosine_weighted_corner_rectangle(double a, double b, double h)
{
    const double x = a / h;
    const double y = b / h;
    const double sx = std::sqrt(1.0 + x * x);
    const double sy = std::sqrt(1.0 + y * y);
    return 0.5 * (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy));
}

// The same for the normal through the rectangle's centre (four corner pieces).
inline double cosine_weighted_centred_rectangle(double a, double b, double h)
{
    return 4.0 * cosine_weighted_corner_rectangle(0.5 * a, 0.5 * b, h);
}

// Differential area on the axis of a parallel disk of radius r at height h:
// π sin²(half-angle) = π r² / (r² + h²).
inline double cosine_weighted_disk(double r, double h)
{
    return std::numbers::pi * r * r / (r * r + h * h);
}

}  // namespace xilight::lighting::test
