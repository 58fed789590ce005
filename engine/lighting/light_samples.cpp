#include "lighting/light_samples.hpp"

#include "lighting/area_light.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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

// The emitter's plane, for ordering points across it: the area-weighted
// mean of its triangles' normals, and as first axis its longest outline edge (an edge
// that only one triangle has), which for a rectangle is one of its sides.
struct EmitterAxes {
    glm::vec3 u, v;
};

EmitterAxes emitter_axes(std::span<const glm::vec3> corners) {
    glm::dvec3 normal(0.0);
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3)
        normal += glm::cross(glm::dvec3(corners[t + 1] - corners[t]), glm::dvec3(corners[t + 2] - corners[t]));
    const glm::vec3 n = glm::length(normal) > 0.0 ? glm::vec3(glm::normalize(normal)) : glm::vec3(0, 0, 1);
    // Count each edge, its ends in a fixed order, over all triangles.
    using Corner = std::array<float, 3>;
    std::map<std::pair<Corner, Corner>, int> edges;
    auto key = [](glm::vec3 a, glm::vec3 b) {
        Corner x{a.x, a.y, a.z}, y{b.x, b.y, b.z};
        return x < y ? std::pair(x, y) : std::pair(y, x);
    };
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3)
        for (int e = 0; e < 3; ++e) ++edges[key(corners[t + e], corners[t + (e + 1) % 3])];
    glm::vec3 longest(0.0f);
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
        for (int e = 0; e < 3; ++e) {
            const glm::vec3 a = corners[t + e], b = corners[t + (e + 1) % 3];
            const glm::vec3 across = (b - a) - glm::dot(b - a, n) * n;
            if (edges.at(key(a, b)) == 1 && glm::length(across) > glm::length(longest)) longest = across;
        }
    }
    if (!(glm::length(longest) > 0.0f)) longest = glm::cross(n, std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0));
    const glm::vec3 u = glm::normalize(longest);
    return {u, glm::cross(n, u)};
}

// The part across its strip that each of `count` points takes: a
// permutation whose pairs (i, rank) spread over the square in every
// direction. From 5 points on, the first two strips and the last two put
// their points near the four corners, so that the four outermost points span
// nearly the whole emitter (the soft test asks them first,
// shaders/shadow_test.glsl). The strips between take the parts between in
// the order of (i + 1/2) times the golden ratio's fraction: a Fibonacci
// lattice's pattern, for any count.
std::vector<std::uint32_t> stratum_ranks(std::uint32_t count) {
    std::vector<std::uint32_t> rank(count);
    const std::uint32_t ends = count >= 5 ? 2 : 0;
    if (ends > 0) {
        rank[0] = 0;
        rank[1] = count - 1;
        rank[count - 2] = 1;
        rank[count - 1] = count - 2;
    }
    std::vector<std::uint32_t> order;  // the strips between, by their golden key
    for (std::uint32_t i = ends; i + ends < count; ++i) order.push_back(i);
    auto key = [](std::uint32_t i) { return std::fmod((i + 0.5) * 0.6180339887498949, 1.0); };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = ends + static_cast<std::uint32_t>(r);
    return rank;
}

}  // namespace

std::vector<glm::vec3> area_light_samples(std::span<const glm::vec3> corners, std::uint32_t count) {
    if (count == 0 || count > max_light_samples) {
        throw std::invalid_argument("area light samples must be between 1 and " + std::to_string(max_light_samples));
    }
    // The points must split the way an occluder's straight edge splits the
    // light. Edges in a scene tend to run along the light's own sides, so the
    // points are stratified along both of its axes (N rooks): cut into
    // `count` strips of equal area across u, point i lies in strip i, at the
    // middle of its strip's area; cut that strip along v into `count` equal
    // parts, it lies in the middle of part stratum_ranks[i]. No two points
    // then fall behind an edge along u or v together, and the golden pattern
    // keeps them apart in other directions. The areas are counted over a dense
    // Hammersley set standing for the emitter, 32 points to a part, and each
    // point is the dense point of its part nearest the part's middle, which
    // keeps it on the emitter whatever its shape.
    const std::vector<glm::vec3> dense = hammersley_points(corners, 32 * count * count);
    const EmitterAxes axes = emitter_axes(corners);
    std::vector<std::size_t> by_u(dense.size());
    for (std::size_t d = 0; d < dense.size(); ++d) by_u[d] = d;
    std::sort(by_u.begin(), by_u.end(), [&](std::size_t a, std::size_t b) {
        return glm::dot(dense[a], axes.u) < glm::dot(dense[b], axes.u);
    });
    const std::vector<std::uint32_t> rank = stratum_ranks(count);
    const std::size_t strip = dense.size() / count;
    std::vector<glm::vec3> points;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::vector<glm::vec3> members;
        for (std::size_t d = i * strip; d < (i + 1) * strip; ++d) members.push_back(dense[by_u[d]]);
        std::sort(members.begin(), members.end(),
                  [&](glm::vec3 a, glm::vec3 b) { return glm::dot(a, axes.v) < glm::dot(b, axes.v); });
        // The part's dense points, and the one nearest the middle of the part's area.
        const std::size_t begin = rank[i] * strip / count, end = std::max(begin + 1, (rank[i] + 1) * strip / count);
        const glm::vec3 middle_u = dense[by_u[i * strip + strip / 2]];
        const glm::vec3 middle_v = members[(begin + end) / 2];
        const glm::vec3 target = middle_u + glm::dot(middle_v - middle_u, axes.v) * axes.v;
        const std::vector<glm::vec3> part(members.begin() + static_cast<std::ptrdiff_t>(begin),
                                          members.begin() + static_cast<std::ptrdiff_t>(end));
        points.push_back(part[nearest(part, target)]);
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
