// A bounding-volume hierarchy over the scene's triangles: the probes' rays
// (the capture runs once per scene, on the CPU) and the visibility of each
// probe from the points it lights, here and, packed, in shaders/bvh.glsl.
// Binned surface-area heuristic build; closest-hit and segment queries.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace xilight::gi {

struct Triangle {
    glm::vec3 a, b, c;  // counter-clockwise seen from the front
    std::uint32_t id = 0;  // the caller's index, returned with hits
};

// The tree as shaders/bvh.glsl reads it (std430), for a traversal without a
// stack: nodes in depth-first order (an inner node's left child follows it),
// each with the node to go to when its box is missed or its leaf is done.
struct PackedBvhNode {
    glm::vec3 lo;
    std::uint32_t miss = 0;  // next node when this one is missed or done; the node count at the end
    glm::vec3 hi;
    std::uint32_t first = 0;  // leaf: first triangle
    std::uint32_t count = 0;  // leaf: triangles; 0 for inner nodes
    std::uint32_t padding[3]{};
};
static_assert(sizeof(PackedBvhNode) == 48);

// Triangles as three vec4 each: the first corner and the two edges from it.
struct PackedBvh {
    std::vector<PackedBvhNode> nodes;
    std::vector<glm::vec4> triangles;
};

struct Hit {
    float distance = std::numeric_limits<float>::infinity();  // infinity: no hit
    std::uint32_t id = 0;
    float u = 0.0f, v = 0.0f;  // barycentric coordinates of b and c
    bool front = true;         // the ray met the triangle's front (counter-clockwise) side
    bool hit() const { return distance < std::numeric_limits<float>::infinity(); }
};

class Bvh {
public:
    explicit Bvh(std::span<const Triangle> triangles);

    // The nearest triangle along origin + t * direction with t in (min_t, max_t).
    Hit closest(glm::vec3 origin, glm::vec3 direction, float min_t = 0.0f,
                float max_t = std::numeric_limits<float>::infinity()) const;

    // Whether any triangle, either side, lies strictly between `from` and `to`.
    bool blocked(glm::vec3 from, glm::vec3 to) const;

    std::size_t node_count() const { return nodes_.size(); }
    PackedBvh packed() const;

private:
    struct Node {
        glm::vec3 lo, hi;
        std::uint32_t first = 0;  // leaf: first triangle; inner: the right child (the left follows the node)
        std::uint32_t count = 0;  // leaf: triangles; 0 for inner nodes
    };
    std::uint32_t build(std::uint32_t first, std::uint32_t count, int depth);

    std::vector<Triangle> triangles_;
    std::vector<glm::vec3> centroids_;
    std::vector<Node> nodes_;
};

}  // namespace xilight::gi
