// The probe grid: probes at the centres of box cells that tile the scene's
// bounds, so that none sits on the bounding walls of a room.
#pragma once

#include "gi/bvh.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>

namespace xilight::gi {

struct ProbeGrid {
    glm::vec3 origin{0.0f};   // the first probe (cell centre)
    glm::vec3 spacing{1.0f};  // between neighbouring probes, per axis
    glm::uvec3 counts{1u};    // probes per axis, each at least 2

    std::uint32_t probe_count() const { return counts.x * counts.y * counts.z; }
    // Probe index of grid coordinates (x fastest), and back.
    std::uint32_t index(glm::uvec3 cell) const { return cell.x + counts.x * (cell.y + counts.y * cell.z); }
    glm::uvec3 cell(std::uint32_t index) const;
    glm::vec3 position(glm::uvec3 cell) const { return origin + glm::vec3(cell) * spacing; }
    float min_spacing() const { return glm::min(spacing.x, glm::min(spacing.y, spacing.z)); }
};

// The largest probe count the renderer accepts (its atlases are 2D images).
inline constexpr std::uint32_t max_probes = 32768;

// Cells as close to cubes as the bounds allow: either `spacing` (scene units)
// or, without it, about `budget` probes in all. Every axis spans at least a
// tenth of the largest and gets at least 2 probes, so that flat scenes still
// have probes beside their surfaces. Throws std::invalid_argument
// when the result would exceed max_probes or the bounds are empty.
ProbeGrid fit_probe_grid(glm::vec3 bounds_min, glm::vec3 bounds_max, std::uint32_t budget,
                         std::optional<float> spacing = std::nullopt);

// The grid with one more layer of probes, at its spacing, beyond each of its
// six sides where the camera stands beyond the grid and surfaces facing out
// lie beyond its outermost layer: the outside of a model seen from around it
// (an engine's top and ends) has no probe in front of it otherwise, and its
// points would take only probes behind them, inside the model. Every other
// probe stays where it was. A room's walls, which face in, add none, nor do
// a building's outer walls seen from inside it. Layers that would exceed
// max_probes are left out.
ProbeGrid with_outer_layers(const ProbeGrid& grid, std::span<const Triangle> triangles, glm::vec3 camera);

}  // namespace xilight::gi
