// Internal to the glTF loader: reading accessors after checking every field
// that decides which bytes they cover, so a bad file throws instead of reading
// out of bounds or allocating what its counts claim.
#pragma once

#include "scene/gltf_context.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <initializer_list>
#include <string_view>
#include <vector>

namespace xilight::scene::gltf {

// A float VEC3 accessor (POSITION, NORMAL). `role` names its use in messages,
// e.g. "POSITION of mesh 0 primitive 1". Values are returned as stored, NaN included.
std::vector<glm::vec3> read_float_vec3(const LoadContext& context, int accessor, std::string_view role);

// A vertex attribute of one of `types` (TINYGLTF_TYPE_VEC2 ...), as vec4s
// padded with (0, 0, 0, 1). With `normalized_integers`, normalized unsigned
// bytes and shorts are accepted besides floats and mapped to [0, 1]
// (TEXCOORD_n, COLOR_0); otherwise floats only (TANGENT).
std::vector<glm::vec4> read_vertex_attribute(const LoadContext& context, int accessor, std::string_view role,
                                            std::initializer_list<int> types, bool normalized_integers);

// An unsigned byte/short/int SCALAR accessor of vertex indices, each checked
// to be below `vertex_count`.
std::vector<std::uint32_t> read_indices(const LoadContext& context, int accessor, std::string_view role,
                                        std::size_t vertex_count);

}  // namespace xilight::scene::gltf
