// Builds small glTF documents in code for the loader tests: one binary buffer,
// one buffer view per accessor, written as .gltf (base64 data URI) or .glb.
#pragma once

#include "support/base64.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace xilight::scene::test {

inline constexpr int gl_unsigned_byte = 5121;
inline constexpr int gl_unsigned_short = 5123;
inline constexpr int gl_unsigned_int = 5125;
inline constexpr int gl_float = 5126;

class GltfBuilder {
public:
    GltfBuilder();

    // The document, editable: tests break it on purpose.
    nlohmann::json json;
    // Buffers written after the binary one (buffer 0), e.g. a meshopt fallback.
    nlohmann::json extra_buffers = nlohmann::json::array();

    int add_vec3(const std::vector<glm::vec3>& values);  // float VEC3 accessor
    int add_vec2(const std::vector<glm::vec2>& values);  // float VEC2 accessor
    // A float accessor of `type` ("SCALAR", "VEC4", "MAT4" ...), values element after element.
    int add_floats(const std::vector<float>& values, const char* type);
    // Float SCALARs with their "min" and "max", as glTF requires of an animation's key times.
    int add_key_times(const std::vector<float>& times);
    int add_indices(const std::vector<std::uint32_t>& indices, int component_type);
    // An accessor of raw little-endian bytes, e.g. normalized unsigned bytes.
    int add_raw_accessor(const std::vector<unsigned char>& bytes, int component_type, const char* type,
                         std::size_t count, bool normalized);
    // A buffer view of `bytes` (an image in the binary buffer).
    int add_buffer_view(const std::vector<unsigned char>& bytes);

    // A mesh of one triangle-list primitive; normals < 0 means none, indices < 0 none.
    int add_mesh(int positions, int normals = -1, int indices = -1, int material = -1);
    int add_node(nlohmann::json node, bool root = true);  // a root is listed in scene 0
    int add_child_node(int parent, nlohmann::json node);
    int add_material(nlohmann::json material);

    // The one-triangle mesh (0,0,0) (1,0,0) (0,1,0) facing +Z, with normals and u16 indices.
    int add_triangle_mesh(int material = -1);

    std::filesystem::path write_gltf(const std::filesystem::path& file) const;
    std::filesystem::path write_glb(const std::filesystem::path& file) const;
    std::vector<unsigned char> glb_bytes() const;

private:
    int add_accessor(const void* data, std::size_t size, int component_type, const char* type, std::size_t count);
    std::vector<unsigned char> binary_;
};

// One node named "triangle" holding add_triangle_mesh(): the file the error
// tests break in one place.
GltfBuilder triangle_scene();

using xilight::test::base64_encode;  // support/base64.hpp

// An empty directory for the running test, under the system temp directory.
std::filesystem::path fresh_test_directory();

}  // namespace xilight::scene::test
