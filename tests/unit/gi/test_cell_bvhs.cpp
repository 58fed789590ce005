// Each probe cell's tree answers, for every segment within the cell, what
// the whole scene's BVH answers, and the trees are walked as the shader walks
// them (shaders/bvh.glsl: miss links, no stack).
#include "gi/cell_bvhs.hpp"

#include "random_triangles.hpp"

#include <gtest/gtest.h>

#include <random>

namespace xilight::gi {
namespace {

// shaders/bvh.glsl's segment_blocked, on the CPU.
bool blocked_in_tree(const CellBvhs& cells, std::uint32_t tree, glm::vec3 from, glm::vec3 to) {
    const glm::vec3 d = to - from;
    const glm::vec3 inverse = 1.0f / glm::mix(d, glm::vec3(1e-30f), glm::equal(d, glm::vec3(0.0f)));
    std::uint32_t node = cells.trees[tree].x;
    const std::uint32_t end = cells.trees[tree].y;
    while (node < end) {
        const PackedBvhNode& n = cells.packed.nodes[node];
        const glm::vec3 t0 = (n.lo - from) * inverse, t1 = (n.hi - from) * inverse;
        const glm::vec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
        if (std::max({near.x, near.y, near.z, 0.0f}) > std::min({far.x, far.y, far.z, 1.0f})) {
            node = n.miss;
            continue;
        }
        if (n.count == 0) {
            ++node;
            continue;
        }
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
            const Triangle t{glm::vec3(cells.packed.triangles[3 * i]),
                             glm::vec3(cells.packed.triangles[3 * i]) + glm::vec3(cells.packed.triangles[3 * i + 1]),
                             glm::vec3(cells.packed.triangles[3 * i]) + glm::vec3(cells.packed.triangles[3 * i + 2]), 0};
            if (Bvh(std::vector<Triangle>{t}).blocked(from, to)) return true;
        }
        node = n.miss;
    }
    return false;
}

TEST(CellBvhs, EachCellAnswersForItsSegmentsAsTheWholeSceneDoes) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> coord(-1.0f, 9.0f), small(-0.6f, 0.6f);
    std::vector<Triangle> triangles = random_triangles(random, 600, -1.0f, 9.0f, 0.6f);
    // A big floor and wall across many cells.
    triangles.push_back({{-5, 0.3f, -5}, {20, 0.3f, -5}, {-5, 0.3f, 20}, 600});
    triangles.push_back({{4.05f, -5, -5}, {4.05f, 20, -5}, {4.05f, -5, 20}, 601});
    const Bvh scene(triangles);
    ProbeCapture capture;
    capture.grid.counts = glm::uvec3(5, 4, 6);
    capture.grid.spacing = glm::vec3(2.0f, 2.5f, 1.6f);
    capture.grid.origin = glm::vec3(0.0f);
    // Some probes moved off their grid positions, as relocation does.
    for (std::uint32_t p = 0; p < capture.grid.probe_count(); ++p) {
        const glm::vec3 home = capture.grid.position(capture.grid.cell(p));
        const glm::vec3 moved = p % 3 == 0 ? 0.4f * capture.grid.spacing * glm::vec3(small(random), small(random), small(random)) : glm::vec3(0.0f);
        capture.probes.emplace_back(home + moved, 1.0f);
    }
    const CellBvhs cells = cell_bvhs(capture, triangles);
    ASSERT_EQ(cells.cells, glm::uvec3(4, 3, 5));
    ASSERT_EQ(cells.trees.size(), 4u * 3u * 5u + 1u);
    int blocked = 0, clear = 0;
    for (int s = 0; s < 3000; ++s) {
        // A point anywhere, also outside the grid, and one of its cell's probes.
        const glm::vec3 p(coord(random) * 1.3f - 1.0f, coord(random) * 1.3f - 1.0f, coord(random) * 1.3f - 1.0f);
        const glm::vec3 at = (p - capture.grid.origin) / capture.grid.spacing;
        const glm::uvec3 cell = cell_of(capture.grid, at);
        const glm::uvec3 corner = glm::min(cell + glm::uvec3(random() & 1, random() & 1, random() & 1), capture.grid.counts - 1u);
        const glm::vec3 probe(capture.probes[capture.grid.index(corner)]);
        const std::uint32_t tree = cell.x + cells.cells.x * (cell.y + cells.cells.y * cell.z);
        const bool expected = scene.blocked(p, probe);
        EXPECT_EQ(blocked_in_tree(cells, tree, p, probe), expected) << "segment " << s;
        (expected ? blocked : clear) += 1;
        // The last tree is the whole scene, for any segment.
        const glm::vec3 q(coord(random), coord(random), coord(random));
        EXPECT_EQ(blocked_in_tree(cells, static_cast<std::uint32_t>(cells.trees.size() - 1), p, q), scene.blocked(p, q));
    }
    EXPECT_GT(blocked, 300);
    EXPECT_GT(clear, 300);
    // Cells hold far fewer triangles than the scene.
    std::size_t largest = 0;
    for (std::size_t t = 0; t + 1 < cells.trees.size(); ++t) largest = std::max<std::size_t>(largest, cells.trees[t].y - cells.trees[t].x);
    EXPECT_LT(largest, cells.trees.back().y - cells.trees.back().x);
}

}  // namespace
}  // namespace xilight::gi
