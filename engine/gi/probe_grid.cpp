#include "gi/probe_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace xilight::gi {

glm::uvec3 ProbeGrid::cell(std::uint32_t i) const {
    return {i % counts.x, (i / counts.x) % counts.y, i / (counts.x * counts.y)};
}

ProbeGrid fit_probe_grid(glm::vec3 lo, glm::vec3 hi, std::uint32_t budget, std::optional<float> spacing) {
    const glm::vec3 extent = hi - lo;
    const float largest = std::max({extent.x, extent.y, extent.z});
    if (!(largest > 0.0f) || !std::isfinite(largest)) throw std::invalid_argument("the scene's bounds are empty");
    if (spacing && !(*spacing > 0.0f && std::isfinite(*spacing))) {
        throw std::invalid_argument("the probe spacing must be a finite number > 0");
    }
    if (!spacing && budget < 8) throw std::invalid_argument("the probe budget must be at least 8 (2 per axis)");
    // The grid must hold probes beside surfaces, not only in them: a flat
    // scene (a ground slab) gets a tenth of its largest extent across,
    // centred on it, so that probes stand above and below the ground.
    glm::vec3 sized = glm::max(extent, glm::vec3(0.1f * largest));
    // The cell size whose cubes fill the box with `budget` cells, refined so
    // that the rounded counts stay within the budget.
    auto fit = [&] {
        float size = std::cbrt(sized.x * sized.y * sized.z / static_cast<float>(budget));
        for (int i = 0; i < 64; ++i) {
            const glm::vec3 n = glm::max(glm::ceil(sized / size), glm::vec3(2.0f));
            if (n.x * n.y * n.z <= static_cast<float>(budget)) break;
            size *= 1.02f;
        }
        return size;
    };
    float cell = spacing ? *spacing : fit();
    // An axis at least a cell across is not flat: stretched, its outer probes
    // would stand in the floor and ceiling of a long building, or outside it.
    const glm::vec3 unstretched = glm::mix(sized, extent, glm::greaterThanEqual(extent, glm::vec3(cell)));
    if (unstretched != sized) {
        sized = unstretched;
        if (!spacing) cell = fit();
    }
    const glm::vec3 n = glm::max(glm::ceil(sized / cell - 1e-4f), glm::vec3(2.0f));
    const double total = static_cast<double>(n.x) * n.y * n.z;
    if (total > max_probes) {
        throw std::invalid_argument("a probe spacing of " + std::to_string(cell) + " gives " +
                                    std::to_string(static_cast<long long>(total)) + " probes; at most " +
                                    std::to_string(max_probes) + " are supported");
    }
    ProbeGrid grid;
    grid.counts = glm::uvec3(n);
    grid.spacing = sized / n;  // each probe at the centre of its cell
    grid.origin = lo + 0.5f * grid.spacing - 0.5f * (sized - extent);
    return grid;
}

ProbeGrid with_outer_layers(const ProbeGrid& grid, std::span<const Triangle> triangles, glm::vec3 camera) {
    const glm::vec3 first = grid.origin, last = grid.position(grid.counts - 1u);
    // Per side (axis, low or high): the projected area of surfaces beyond the
    // outermost layer that face out, and the area of that side of the grid.
    glm::vec3 low(0.0f), high(0.0f);
    for (const Triangle& t : triangles) {
        const glm::vec3 twice_area_normal = glm::cross(t.b - t.a, t.c - t.a);
        const glm::vec3 centre = (t.a + t.b + t.c) / 3.0f;
        for (int axis = 0; axis < 3; ++axis) {
            if (centre[axis] < first[axis] && twice_area_normal[axis] < 0.0f) low[axis] -= 0.5f * twice_area_normal[axis];
            if (centre[axis] > last[axis] && twice_area_normal[axis] > 0.0f) high[axis] += 0.5f * twice_area_normal[axis];
        }
    }
    const glm::vec3 span = last - first + grid.spacing;
    const glm::vec3 side_area(span.y * span.z, span.x * span.z, span.x * span.y);
    // A sliver of a side does not pay for a layer of probes: a hundredth of it does.
    const glm::vec3 lo = first - 0.5f * grid.spacing, hi = last + 0.5f * grid.spacing;
    const glm::bvec3 add_low = glm::greaterThan(low, 0.01f * side_area) && glm::lessThan(camera, lo);
    const glm::bvec3 add_high = glm::greaterThan(high, 0.01f * side_area) && glm::greaterThan(camera, hi);
    ProbeGrid extended = grid;
    extended.counts += glm::uvec3(add_low) + glm::uvec3(add_high);
    extended.origin -= glm::vec3(add_low) * grid.spacing;
    if (static_cast<double>(extended.counts.x) * extended.counts.y * extended.counts.z > max_probes) return grid;
    return extended;
}

}  // namespace xilight::gi
