// A bounding-volume hierarchy over the scene's triangles, for the probes'
// rays (the capture runs once per scene, on the CPU). Binned surface-area
// heuristic build; closest-hit queries.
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

    std::size_t node_count() const { return nodes_.size(); }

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
