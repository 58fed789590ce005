#include "lighting/light_samples.hpp"

#include "lighting/area_light.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace xilight::lighting {
namespace {

// Van der Corput's radical inverse of i in base 2: its bits mirrored after the point.
float radical_inverse_2(std::uint32_t i) {
    i = (i << 16u) | (i >> 16u);
    i = ((i & 0x55555555u) << 1u) | ((i & 0xAAAAAAAAu) >> 1u);
    i = ((i & 0x33333333u) << 2u) | ((i & 0xCCCCCCCCu) >> 2u);
    i = ((i & 0x0F0F0F0Fu) << 4u) | ((i & 0xF0F0F0F0u) >> 4u);
    i = ((i & 0x00FF00FFu) << 8u) | ((i & 0xFF00FF00u) >> 8u);
    return static_cast<float>(static_cast<double>(i) / 4294967296.0);
}

// `count` points spread uniformly over the triangles' area: a Hammersley set.
std::vector<glm::vec3> hammersley_points(std::span<const glm::vec3> corners, std::uint32_t count) {
    std::vector<double> cumulative;  // area up to and including each triangle
    double total = 0.0;
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
        total += triangle_area(corners[t], corners[t + 1], corners[t + 2]);
        cumulative.push_back(total);
    }
    if (!(total > 0.0)) throw std::invalid_argument("an area light's emitter has no area to sample");
    std::vector<glm::vec3> points;
    for (std::uint32_t i = 0; i < count; ++i) {
        const double along = (i + 0.5) / count * total;
        const std::size_t t = std::min<std::size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), along) - cumulative.begin(), cumulative.size() - 1);
        const double start = t == 0 ? 0.0 : cumulative[t - 1];
        const double share = cumulative[t] - start;
        // Where in its triangle's share the point falls, in [0, 1].
        const float u = share > 0.0 ? static_cast<float>(std::clamp((along - start) / share, 0.0, 1.0)) : 0.5f;
        const float v = radical_inverse_2(i);
        const float root = std::sqrt(u);
        const glm::vec3& a = corners[3 * t];
        const glm::vec3& b = corners[3 * t + 1];
        const glm::vec3& c = corners[3 * t + 2];
        points.push_back((1.0f - root) * a + root * (1.0f - v) * b + root * v * c);
    }
    return points;
}

std::size_t nearest(const std::vector<glm::vec3>& points, glm::vec3 p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
        if (glm::distance(points[i], p) < glm::distance(points[best], p)) best = i;
    return best;
}

}  // namespace

std::vector<glm::vec3> area_light_samples(std::span<const glm::vec3> corners, std::uint32_t count) {
    if (count == 0 || count > max_light_samples) {
        throw std::invalid_argument("area light samples must be between 1 and " + std::to_string(max_light_samples));
    }
    // Lloyd's relaxation of a Hammersley start over a dense Hammersley set
    // standing for the emitter's area: each point moves to the centre of the
    // area nearest to it, so the points end up about equally spaced, and
    // every straight line (an occluder's edge) has about the share of them on
    // either side that it has of the area. Each centre is snapped to the dense
    // point nearest to it, which keeps it on the emitter whatever its shape.
    const std::vector<glm::vec3> dense = hammersley_points(corners, 64 * count);
    std::vector<glm::vec3> points = hammersley_points(corners, count);
    std::vector<std::size_t> owner(dense.size());
    for (int iteration = 0; iteration < 32; ++iteration) {
        std::vector<glm::dvec3> sum(count, glm::dvec3(0.0));
        std::vector<std::size_t> members(count, 0);
        for (std::size_t d = 0; d < dense.size(); ++d) {
            owner[d] = nearest(points, dense[d]);
            sum[owner[d]] += glm::dvec3(dense[d]);
            ++members[owner[d]];
        }
        for (std::uint32_t i = 0; i < count; ++i)
            if (members[i] > 0) points[i] = dense[nearest(dense, glm::vec3(sum[i] / double(members[i])))];
    }
    return points;
}

std::vector<glm::vec3> disc_triangles(glm::vec3 centre, glm::vec3 axis, float radius, int sides) {
    const glm::vec3 u = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 v = glm::cross(axis, u);
    auto rim = [&](int i) {
        const float angle = 6.28318531f * static_cast<float>(i) / static_cast<float>(sides);
        return centre + radius * (std::cos(angle) * u + std::sin(angle) * v);
    };
    std::vector<glm::vec3> triangles;
    for (int i = 0; i < sides; ++i) triangles.insert(triangles.end(), {centre, rim(i), rim(i + 1)});
    return triangles;
}

}  // namespace xilight::lighting
