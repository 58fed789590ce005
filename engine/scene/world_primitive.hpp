// Turning a triangle list as stored in a file into a Primitive placed by its
// node: node transform applied, front faces kept front-facing, degenerate
// triangles dropped and missing or unusable normals computed from the geometry.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace xilight::scene {

// A triangle list in its node's space, indices already checked against positions.
struct LocalTriangles {
    std::vector<glm::vec3> positions;  // finite
    std::vector<glm::vec3> normals;    // one per position, or empty when the file has none
    // Each one per position, or empty when the file has none.
    std::vector<glm::vec2> uv0, uv1;   // TEXCOORD_0, TEXCOORD_1
    std::vector<glm::vec4> colors;     // COLOR_0, RGBA
    std::vector<glm::vec4> tangents;   // TANGENT: xyz, w the bitangent's sign
    std::vector<std::uint32_t> indices;  // three per triangle
};

// What make_world_primitive fixed, for the loader's warnings, and what it
// cannot fix, for the loader's error.
struct PrimitiveRepairs {
    std::size_t degenerate_triangles = 0;  // dropped: zero area or coincident corners
    std::size_t recomputed_normals = 0;    // zero-length or NaN normals replaced
    // The first vertex its node transforms place beyond max_scene_value
    // (finite in the file, infinite in float once a translation of 1e39 applies).
    std::optional<std::size_t> vertex_out_of_range;
    // How finely the file holds the primitive's world positions: the float32
    // spacing at its largest stored coordinate, through the node's linear
    // part, and the double spacing at its node's origin.
    double float_precision = 0.0, double_precision = 0.0;
    double stored_distance = 0.0;  // the largest stored coordinate, through the node's linear part
    double node_distance = 0.0;    // the largest world-space coordinate of its node's origin
};

// Normals missing from the file become flat per-triangle normals (vertices are
// duplicated). A zero-length or NaN normal is replaced by the area-weighted
// normal of the triangles around its vertex. Vertices no kept triangle uses are
// removed. The result may have no triangles at all.
//
// Positions are relative to the node's world-space origin (world's
// translation column): the caller adds it back, less render space's origin,
// in double precision (place_primitive), once that origin is known.
Primitive make_world_primitive(const LocalTriangles& local, const glm::dmat4& world, std::uint32_t material,
                               PrimitiveRepairs& repairs);

// Moves a primitive made by make_world_primitive by `offset` (its node's
// origin minus render space's), each position rounded to float once.
void place_primitive(Primitive& primitive, const glm::dvec3& offset);

}  // namespace xilight::scene
