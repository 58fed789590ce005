#include "gi/cell_bvhs.hpp"

#include <algorithm>
#include <limits>

namespace xilight::gi {
namespace {

// Appends a tree, moving its links and triangles past what is already there.
void append(PackedBvh& out, const PackedBvh& tree) {
    const auto nodes = static_cast<std::uint32_t>(out.nodes.size());
    const auto triangles = static_cast<std::uint32_t>(out.triangles.size() / 3);
    for (PackedBvhNode n : tree.nodes) {
        n.miss += nodes;
        if (n.count > 0) n.first += triangles;
        out.nodes.push_back(n);
    }
    out.triangles.insert(out.triangles.end(), tree.triangles.begin(), tree.triangles.end());
}

}  // namespace

glm::uvec3 cell_of(const ProbeGrid& grid, glm::vec3 at) {
    const glm::ivec3 last = glm::ivec3(grid.counts) - 2;
    return glm::uvec3(glm::clamp(glm::ivec3(glm::floor(at)), glm::ivec3(0), glm::max(last, glm::ivec3(0))));
}

CellBvhs cell_bvhs(const ProbeCapture& capture, std::span<const Triangle> triangles) {
    const ProbeGrid& grid = capture.grid;
    CellBvhs out;
    out.cells = glm::max(grid.counts, glm::uvec3(2)) - 1u;
    constexpr float far = std::numeric_limits<float>::max();
    // Each cell's box.
    const std::uint32_t count = out.cells.x * out.cells.y * out.cells.z;
    std::vector<glm::vec3> lo(count), hi(count);
    for (std::uint32_t z = 0; z < out.cells.z; ++z) {
        for (std::uint32_t y = 0; y < out.cells.y; ++y) {
            for (std::uint32_t x = 0; x < out.cells.x; ++x) {
                const glm::uvec3 cell(x, y, z);
                const std::uint32_t c = x + out.cells.x * (y + out.cells.y * z);
                lo[c] = grid.position(cell);
                hi[c] = grid.position(cell + 1u);
                for (std::uint32_t i = 0; i < 8; ++i) {
                    const glm::uvec3 corner = glm::min(cell + glm::uvec3(i & 1, (i >> 1) & 1, (i >> 2) & 1), grid.counts - 1u);
                    const glm::vec3 probe(capture.probes[grid.index(corner)]);
                    lo[c] = glm::min(lo[c], probe);
                    hi[c] = glm::max(hi[c], probe);
                }
                for (int a = 0; a < 3; ++a) {
                    if (cell[a] == 0) lo[c][a] = -far;
                    if (cell[a] + 1 == out.cells[a]) hi[c][a] = far;
                }
            }
        }
    }
    // Each triangle into every cell whose box its bounds overlap (a superset of
    // the cells it meets, which costs a few tests and never a wrong answer).
    std::vector<std::vector<Triangle>> in_cell(count);
    for (const Triangle& t : triangles) {
        const glm::vec3 t_lo = glm::min(t.a, glm::min(t.b, t.c)), t_hi = glm::max(t.a, glm::max(t.b, t.c));
        // Relocated probes stretch boxes by up to half a cell: look one cell further each way.
        const glm::ivec3 first = glm::ivec3(cell_of(grid, (t_lo - grid.origin) / grid.spacing)) - 1;
        const glm::ivec3 last = glm::ivec3(cell_of(grid, (t_hi - grid.origin) / grid.spacing)) + 1;
        const glm::ivec3 from = glm::max(first, glm::ivec3(0)), to = glm::min(last, glm::ivec3(out.cells) - 1);
        for (int z = from.z; z <= to.z; ++z) {
            for (int y = from.y; y <= to.y; ++y) {
                for (int x = from.x; x <= to.x; ++x) {
                    const std::uint32_t c = static_cast<std::uint32_t>(x) + out.cells.x * (static_cast<std::uint32_t>(y) +
                                                                                         out.cells.y * static_cast<std::uint32_t>(z));
                    if (glm::all(glm::lessThanEqual(t_lo, hi[c])) && glm::all(glm::greaterThanEqual(t_hi, lo[c]))) {
                        in_cell[c].push_back(t);
                    }
                }
            }
        }
    }
    out.trees.reserve(count + 1);
    auto add_tree = [&](std::span<const Triangle> tris) {
        const auto first = static_cast<std::uint32_t>(out.packed.nodes.size());
        append(out.packed, Bvh(tris).packed());
        out.trees.emplace_back(first, static_cast<std::uint32_t>(out.packed.nodes.size()));
    };
    for (const std::vector<Triangle>& tris : in_cell) add_tree(tris);
    add_tree(triangles);
    return out;
}

}  // namespace xilight::gi
