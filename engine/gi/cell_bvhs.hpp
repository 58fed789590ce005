// The scene's triangles sorted into the probe grid's cells, for the frame's
// visibility tests (shaders/bvh.glsl). A point is lit by the probes at the
// corners of its cell, and a segment between two points of a box stays in
// the box: so whether the point sees a probe is decided by the triangles that
// overlap its cell alone, exactly, and a BVH over those few is traversed in
// a few steps, where one over the whole scene takes many (lavapipe runs
// such divergent loops slowly). The whole scene's BVH comes last, for
// segments that are not in one cell.
#pragma once

#include "gi/bvh.hpp"
#include "gi/probe_capture.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace xilight::gi {

struct CellBvhs {
    PackedBvh packed;                 // every tree, one after another (miss links and triangles absolute)
    std::vector<glm::uvec2> trees;    // per cell (x fastest), then the whole scene: first node, one past the last
    glm::uvec3 cells{1u};             // per axis: the probe counts less one
};

// A cell's box holds its nominal box, its eight probes where the capture moved
// them, and, on the grid's outer cells, everything beyond the grid: points
// outside the grid are lit by its outer cells.
CellBvhs cell_bvhs(const ProbeCapture& capture, std::span<const Triangle> triangles);

// The cell of the grid whose probes light a point at grid coordinates `at`
// ((p - origin) / spacing): as shaders/probes.glsl clamps it.
glm::uvec3 cell_of(const ProbeGrid& grid, glm::vec3 at);

}  // namespace xilight::gi
