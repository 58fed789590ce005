#include "scene/render_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace xilight::scene {

namespace {

template <typename T>
double unit_in_last_place(double magnitude) {
    const double m = std::abs(magnitude);
    if (!(m > 0.0)) return double(std::numeric_limits<T>::denorm_min());
    int exponent = 0;
    std::frexp(m, &exponent);  // m = f * 2^exponent, f in [0.5, 1)
    const double step = std::ldexp(1.0, exponent - std::numeric_limits<T>::digits);
    return std::max(step, double(std::numeric_limits<T>::denorm_min()));
}

}  // namespace

glm::dvec3 render_origin(const glm::dvec3& min, const glm::dvec3& max) {
    const double diagonal = glm::length(max - min);
    if (!(diagonal > 0.0) || !std::isfinite(diagonal)) return glm::dvec3(0.0);
    const glm::dvec3 centre = 0.5 * (min + max);
    const glm::dvec3 distance = glm::abs(centre);
    if (std::max({distance.x, distance.y, distance.z}) <= near_origin_diagonals * diagonal) return glm::dvec3(0.0);
    const double q = std::exp2(std::ceil(std::log2(diagonal)));
    return glm::dvec3(std::round(centre.x / q), std::round(centre.y / q), std::round(centre.z / q)) * q;
}

double float_step(double magnitude) { return unit_in_last_place<float>(magnitude); }
double double_step(double magnitude) { return unit_in_last_place<double>(magnitude); }

}  // namespace xilight::scene
