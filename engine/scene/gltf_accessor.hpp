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

// The component types a vertex attribute may have: glTF 2.0's, and those
// KHR_mesh_quantization adds when the file uses it (LoadContext::quantized).
enum class Components {
    floats,                        // TANGENT, and POSITION and NORMAL without quantization
    floats_or_normalized_unsigned, // TEXCOORD_n, COLOR_0, WEIGHTS_n: also normalized unsigned bytes and shorts
    floats_or_normalized,          // rotations and weights an animation outputs: also any normalized bytes and shorts
    quantized_position,            // POSITION, TEXCOORD_n quantized: also (un)signed bytes and shorts, normalized or not
    quantized_direction,           // NORMAL, TANGENT quantized: also normalized signed bytes and shorts
    unsigned_integers,             // JOINTS_n: unsigned bytes and shorts, not normalized
};

// A vertex attribute of one of `types` (TINYGLTF_TYPE_VEC2 ...), as vec4s
// padded with (0, 0, 0, 1). Integer components are converted as glTF says:
// normalized ones to [0, 1] (unsigned) or [-1, 1] (signed), others to their
// value. `role` names its use in messages, e.g. "POSITION of mesh 0
// primitive 1". Values are returned as stored, NaN included.
std::vector<glm::vec4> read_vertex_attribute(const LoadContext& context, int accessor, std::string_view role,
                                            std::initializer_list<int> types, Components components);

// Every component of an accessor of `type` (TINYGLTF_TYPE_SCALAR ...
// TINYGLTF_TYPE_MAT4), element after element, converted as above. Matrices
// are column-major, as glTF stores them; only float ones lie unpadded, so
// read them with Components::floats.
std::vector<float> read_floats(const LoadContext& context, int accessor, std::string_view role, int type,
                               Components components);

// The same for a VEC3 attribute (POSITION, NORMAL).
std::vector<glm::vec3> read_vec3(const LoadContext& context, int accessor, std::string_view role, Components components);

// An unsigned byte/short/int SCALAR accessor of vertex indices, each checked
// to be below `vertex_count`.
std::vector<std::uint32_t> read_indices(const LoadContext& context, int accessor, std::string_view role,
                                        std::size_t vertex_count);

}  // namespace xilight::scene::gltf
