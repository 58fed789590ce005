#include "gi/bvh.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>

namespace xilight::gi {
namespace {

constexpr int bins = 12;
constexpr std::uint32_t leaf_size = 4;
constexpr int max_depth = 48;

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};
    void grow(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    float area() const {
        const glm::vec3 e = glm::max(hi - lo, glm::vec3(0.0f));
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

Box bounds_of(const Triangle& t) {
    Box b;
    b.grow(t.a);
    b.grow(t.b);
    b.grow(t.c);
    return b;
}

// Slab test; the near distance, or infinity when the ray misses the box.
float enter(glm::vec3 lo, glm::vec3 hi, glm::vec3 origin, glm::vec3 inverse, float min_t, float max_t) {
    const glm::vec3 t0 = (lo - origin) * inverse, t1 = (hi - origin) * inverse;
    const glm::vec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
    const float t_near = std::max({near.x, near.y, near.z, min_t});
    const float t_far = std::min({far.x, far.y, far.z, max_t});
    return t_near <= t_far ? t_near : std::numeric_limits<float>::infinity();
}

// Möller-Trumbore, both sides: the distance along origin + t * direction, or a negative value for a miss.
float intersect(const Triangle& tri, glm::vec3 origin, glm::vec3 direction, float& u, float& v, float& det) {
    const glm::vec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::vec3 p = glm::cross(direction, e2);
    det = glm::dot(e1, p);
    if (det == 0.0f || !std::isfinite(det)) return -1.0f;
    const float inv = 1.0f / det;
    const glm::vec3 s = origin - tri.a;
    u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return -1.0f;
    const glm::vec3 q = glm::cross(s, e1);
    v = glm::dot(direction, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return -1.0f;
    return glm::dot(e2, q) * inv;
}

}  // namespace

Bvh::Bvh(std::span<const Triangle> triangles) : triangles_(triangles.begin(), triangles.end()) {
    centroids_.reserve(triangles_.size());
    for (const Triangle& t : triangles_) centroids_.push_back((t.a + t.b + t.c) / 3.0f);
    nodes_.reserve(2 * triangles_.size() / leaf_size + 1);
    if (!triangles_.empty()) build(0, static_cast<std::uint32_t>(triangles_.size()), 0);
}

std::uint32_t Bvh::build(std::uint32_t first, std::uint32_t count, int depth) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    Box box, centres;
    for (std::uint32_t i = first; i < first + count; ++i) {
        box.grow(bounds_of(triangles_[i]));
        centres.grow(centroids_[i]);
    }
    nodes_[index].lo = box.lo;
    nodes_[index].hi = box.hi;
    auto make_leaf = [&] {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    };
    if (count <= leaf_size || depth >= max_depth) return make_leaf();
    // The split with the smallest surface-area cost over `bins` buckets on each axis.
    float best_cost = box.area() * static_cast<float>(count);  // of not splitting
    int best_axis = -1, best_bin = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const float lo = centres.lo[axis], hi = centres.hi[axis];
        if (!(hi > lo)) continue;
        std::array<Box, bins> bin_box;
        std::array<std::uint32_t, bins> bin_count{};
        const float scale = bins / (hi - lo);
        for (std::uint32_t i = first; i < first + count; ++i) {
            const int b = std::min(bins - 1, static_cast<int>((centroids_[i][axis] - lo) * scale));
            bin_box[b].grow(bounds_of(triangles_[i]));
            ++bin_count[b];
        }
        std::array<float, bins> right_cost{};
        Box right;
        std::uint32_t right_n = 0;
        for (int b = bins - 1; b > 0; --b) {
            right.grow(bin_box[b]);
            right_n += bin_count[b];
            right_cost[b] = right.area() * static_cast<float>(right_n);
        }
        Box left;
        std::uint32_t left_n = 0;
        for (int b = 0; b < bins - 1; ++b) {
            left.grow(bin_box[b]);
            left_n += bin_count[b];
            const float cost = left.area() * static_cast<float>(left_n) + right_cost[b + 1];
            if (left_n > 0 && left_n < count && cost < best_cost) {
                best_cost = cost;
                best_axis = axis;
                best_bin = b;
            }
        }
    }
    if (best_axis < 0) return make_leaf();
    const float lo = centres.lo[best_axis], scale = bins / (centres.hi[best_axis] - lo);
    std::uint32_t middle = first;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const int b = std::min(bins - 1, static_cast<int>((centroids_[i][best_axis] - lo) * scale));
        if (b <= best_bin) {
            std::swap(triangles_[i], triangles_[middle]);
            std::swap(centroids_[i], centroids_[middle]);
            ++middle;
        }
    }
    build(first, middle - first, depth + 1);  // the left child is index + 1
    nodes_[index].first = build(middle, first + count - middle, depth + 1);
    return index;
}

Hit Bvh::closest(glm::vec3 origin, glm::vec3 direction, float min_t, float max_t) const {
    Hit best;
    if (nodes_.empty()) return best;
    const glm::vec3 inverse = 1.0f / direction;  // infinities for axis-parallel rays are what the slab test wants
    std::array<std::uint32_t, 2 * max_depth + 2> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (enter(node.lo, node.hi, origin, inverse, min_t, std::min(max_t, best.distance)) ==
            std::numeric_limits<float>::infinity()) {
            continue;
        }
        if (node.count == 0) {
            const std::uint32_t left = static_cast<std::uint32_t>(&node - nodes_.data()) + 1, right = node.first;
            const float t_left = enter(nodes_[left].lo, nodes_[left].hi, origin, inverse, min_t, best.distance);
            const float t_right = enter(nodes_[right].lo, nodes_[right].hi, origin, inverse, min_t, best.distance);
            // The nearer child last, so that it is visited first.
            if (t_left < t_right) {
                stack[top++] = right;
                stack[top++] = left;
            } else {
                stack[top++] = left;
                stack[top++] = right;
            }
            continue;
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            // Ties keep the lower id, so results do not depend on the tree.
            const Triangle& tri = triangles_[i];
            float u = 0.0f, v = 0.0f, det = 0.0f;
            const float t = intersect(tri, origin, direction, u, v, det);
            if (!(t > min_t && t < max_t)) continue;
            if (t < best.distance || (t == best.distance && tri.id < best.id)) {
                best = {t, tri.id, u, v, det > 0.0f};  // det > 0: the ray runs against the normal
            }
        }
    }
    return best;
}

bool Bvh::blocked(glm::vec3 from, glm::vec3 to) const {
    if (nodes_.empty()) return false;
    // t runs from 0 at `from` to 1 at `to`; the ends themselves do not count.
    const glm::vec3 direction = to - from;
    const glm::vec3 inverse = 1.0f / direction;
    std::array<std::uint32_t, 2 * max_depth + 2> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if (enter(node.lo, node.hi, from, inverse, 0.0f, 1.0f) == std::numeric_limits<float>::infinity()) continue;
        if (node.count == 0) {
            stack[top++] = node.first;
            stack[top++] = index + 1;
            continue;
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            float u = 0.0f, v = 0.0f, det = 0.0f;
            const float t = intersect(triangles_[i], from, direction, u, v, det);
            if (t > 0.0f && t < 1.0f) return true;
        }
    }
    return false;
}

PackedBvh Bvh::packed() const {
    PackedBvh out;
    out.nodes.resize(nodes_.size());
    // Depth first, each node's miss link is where its parent's would lead, or for a left child its sibling.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> todo;  // node, its miss link
    if (!nodes_.empty()) todo.emplace_back(0, static_cast<std::uint32_t>(nodes_.size()));
    while (!todo.empty()) {
        const auto [index, miss] = todo.back();
        todo.pop_back();
        const Node& n = nodes_[index];
        out.nodes[index] = {.lo = n.lo, .miss = miss, .hi = n.hi, .first = n.count > 0 ? n.first : 0, .count = n.count};
        if (n.count == 0) {
            todo.emplace_back(index + 1, n.first);
            todo.emplace_back(n.first, miss);
        }
    }
    // An empty tree still gets a root for the shader to read: an inner node whose only way on is the end.
    if (out.nodes.empty()) out.nodes.push_back({.miss = 1});
    out.triangles.reserve(3 * triangles_.size());
    for (const Triangle& t : triangles_) {
        out.triangles.emplace_back(t.a, 0.0f);
        out.triangles.emplace_back(t.b - t.a, 0.0f);
        out.triangles.emplace_back(t.c - t.a, 0.0f);
    }
    return out;
}

}  // namespace xilight::gi
