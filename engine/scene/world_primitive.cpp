#include "scene/world_primitive.hpp"

#include "scene/render_space.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace xilight::scene {

namespace {

// A triangle whose doubled area is below this fraction of its longest edge
// squared is a line or a point at float precision.
constexpr float degenerate_area_ratio = 1e-6f;

constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();

struct Triangle {
    std::array<std::uint32_t, 3> corners;
    glm::vec3 doubled_area_normal;  // cross product of two edges: direction and twice the area
};

// Transforms normals like the inverse transpose does, up to a positive factor,
// and stays defined when the matrix is singular: the cofactor matrix with the
// determinant's sign.
glm::mat3 normal_matrix(const glm::mat3& linear) {
    const glm::mat3 cofactor(glm::cross(linear[1], linear[2]), glm::cross(linear[2], linear[0]),
                             glm::cross(linear[0], linear[1]));
    return glm::determinant(linear) < 0.0f ? -cofactor : cofactor;
}

bool is_unit(const glm::vec3& n) {
    return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) && std::abs(glm::length(n) - 1.0f) < 1e-3f;
}

// Zero-length, NaN or infinite input, or a length that underflows, gives a
// non-unit result, which the caller treats as "no usable normal".
glm::vec3 try_normalize(const glm::vec3& v) {
    const float length = glm::length(v);
    return length > 0.0f ? v / length : glm::vec3(0.0f);
}

std::vector<Triangle> kept_triangles(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                                     bool flip_winding, std::size_t& degenerate) {
    std::vector<Triangle> triangles;
    triangles.reserve(indices.size() / 3);
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        std::array<std::uint32_t, 3> corners{indices[i], indices[i + 1], indices[i + 2]};
        // A mirroring transform turns counter-clockwise into clockwise.
        if (flip_winding) std::swap(corners[1], corners[2]);
        const glm::vec3 a = positions[corners[0]], b = positions[corners[1]], c = positions[corners[2]];
        const glm::vec3 normal = glm::cross(b - a, c - a);
        const float longest_squared = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
        if (!(glm::length(normal) > degenerate_area_ratio * longest_squared)) {
            ++degenerate;
            continue;
        }
        triangles.push_back({corners, normal});
    }
    return triangles;
}

// The attributes besides position and normal of vertex `v`, tangents in world space.
struct VertexAttributes {
    const LocalTriangles& local;
    glm::mat3 linear;

    Vertex vertex(std::size_t v, const glm::vec3& position, const glm::vec3& normal) const {
        Vertex out{position, normal};
        if (!local.uv0.empty()) out.uv0 = local.uv0[v];
        if (!local.uv1.empty()) out.uv1 = local.uv1[v];
        if (!local.colors.empty()) out.color = local.colors[v];
        if (!local.tangents.empty()) {
            const glm::vec3 t = try_normalize(linear * glm::vec3(local.tangents[v]));
            // A tangent that is not usable leaves the shader to derive one.
            if (is_unit(t)) out.tangent = glm::vec4(t, local.tangents[v].w < 0.0f ? -1.0f : 1.0f);
        }
        return out;
    }
};

Primitive flat_shaded(const std::vector<glm::vec3>& positions, const std::vector<Triangle>& triangles,
                      const VertexAttributes& attributes) {
    Primitive primitive;
    primitive.vertices.reserve(triangles.size() * 3);
    primitive.indices.reserve(triangles.size() * 3);
    for (const Triangle& triangle : triangles) {
        const glm::vec3 normal = glm::normalize(triangle.doubled_area_normal);
        for (std::uint32_t corner : triangle.corners) {
            primitive.indices.push_back(std::uint32_t(primitive.vertices.size()));
            primitive.vertices.push_back(attributes.vertex(corner, positions[corner], normal));
        }
    }
    return primitive;
}

// Replaces each non-unit normal by the area-weighted normal of the triangles
// that use its vertex, or by the first such triangle's when they cancel out.
std::size_t recompute_bad_normals(std::vector<glm::vec3>& normals, const std::vector<Triangle>& triangles) {
    std::vector<glm::vec3> area_weighted(normals.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> first_face(normals.size(), glm::vec3(0.0f));
    for (const Triangle& triangle : triangles) {
        for (std::uint32_t corner : triangle.corners) {
            area_weighted[corner] += triangle.doubled_area_normal;
            if (first_face[corner] == glm::vec3(0.0f)) first_face[corner] = triangle.doubled_area_normal;
        }
    }
    std::size_t recomputed = 0;
    for (std::size_t v = 0; v < normals.size(); ++v) {
        if (is_unit(normals[v]) || first_face[v] == glm::vec3(0.0f)) continue;  // fine, or used by no triangle
        const glm::vec3 smooth = try_normalize(area_weighted[v]);
        normals[v] = is_unit(smooth) ? smooth : glm::normalize(first_face[v]);
        ++recomputed;
    }
    return recomputed;
}

// Keeps the vertices the triangles use, in their original order.
Primitive compacted(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                    const std::vector<Triangle>& triangles, const VertexAttributes& attributes) {
    std::vector<std::uint32_t> new_index(positions.size(), unused);
    for (const Triangle& triangle : triangles) {
        for (std::uint32_t corner : triangle.corners) new_index[corner] = 0;
    }
    Primitive primitive;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        if (new_index[v] == unused) continue;
        new_index[v] = std::uint32_t(primitive.vertices.size());
        primitive.vertices.push_back(attributes.vertex(v, positions[v], normals[v]));
    }
    primitive.indices.reserve(triangles.size() * 3);
    for (const Triangle& triangle : triangles) {
        for (std::uint32_t corner : triangle.corners) primitive.indices.push_back(new_index[corner]);
    }
    return primitive;
}

}  // namespace

Primitive make_world_primitive(const LocalTriangles& local, const glm::dmat4& world, std::uint32_t material,
                               PrimitiveRepairs& repairs) {
    const glm::dmat3 linear_exact(world);
    const glm::mat3 linear(linear_exact);
    const glm::dvec3 node_origin(world[3]);
    const double node_distance = std::max({std::abs(node_origin.x), std::abs(node_origin.y), std::abs(node_origin.z)});
    double largest_stored = 0.0;
    std::vector<glm::vec3> positions(local.positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 relative = linear_exact * glm::dvec3(local.positions[v]);
        positions[v] = glm::vec3(relative);
        const glm::dvec3 size = glm::abs(relative);
        const double distance = node_distance + std::max({size.x, size.y, size.z});
        if (!repairs.vertex_out_of_range && !(distance <= max_scene_value)) repairs.vertex_out_of_range = v;
        const glm::vec3 stored = glm::abs(local.positions[v]);
        largest_stored = std::max(largest_stored, double(std::max({stored.x, stored.y, stored.z})));
    }
    const double stretch = std::max({glm::length(linear_exact[0]), glm::length(linear_exact[1]), glm::length(linear_exact[2])});
    repairs.float_precision = float_step(largest_stored) * stretch;
    repairs.double_precision = double_step(node_distance);
    repairs.stored_distance = largest_stored * stretch;
    repairs.node_distance = node_distance;

    const std::vector<Triangle> triangles =
        kept_triangles(positions, local.indices, glm::determinant(linear) < 0.0f, repairs.degenerate_triangles);

    const VertexAttributes attributes{local, linear};
    Primitive primitive;
    if (local.normals.empty()) {
        primitive = flat_shaded(positions, triangles, attributes);
    } else {
        const glm::mat3 to_world_normal = normal_matrix(linear);
        std::vector<glm::vec3> normals(local.normals.size());
        for (std::size_t v = 0; v < normals.size(); ++v) normals[v] = try_normalize(to_world_normal * local.normals[v]);
        repairs.recomputed_normals += recompute_bad_normals(normals, triangles);
        primitive = compacted(positions, normals, triangles, attributes);
    }
    primitive.material = material;
    return primitive;
}

void place_primitive(Primitive& primitive, const glm::dvec3& offset) {
    for (Vertex& vertex : primitive.vertices) vertex.position = glm::vec3(glm::dvec3(vertex.position) + offset);
}

}  // namespace xilight::scene
