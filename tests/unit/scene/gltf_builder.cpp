#include "gltf_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>

namespace xilight::scene::test {

GltfBuilder::GltfBuilder() {
    json = {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", nlohmann::json::array({nlohmann::json{{"nodes", nlohmann::json::array()}}})},
            {"nodes", nlohmann::json::array()},
            {"meshes", nlohmann::json::array()},
            {"accessors", nlohmann::json::array()},
            {"bufferViews", nlohmann::json::array()}};
}

int GltfBuilder::add_accessor(const void* data, std::size_t size, int component_type, const char* type,
                              std::size_t count) {
    while (binary_.size() % 4 != 0) binary_.push_back(0);
    const std::size_t offset = binary_.size();
    binary_.resize(offset + size);
    std::memcpy(binary_.data() + offset, data, size);
    json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    json["accessors"].push_back({{"bufferView", json["bufferViews"].size() - 1},
                                 {"componentType", component_type},
                                 {"count", count},
                                 {"type", type}});
    return int(json["accessors"].size() - 1);
}

int GltfBuilder::add_raw_accessor(const std::vector<unsigned char>& bytes, int component_type, const char* type,
                                  std::size_t count, bool normalized) {
    const int index = add_accessor(bytes.data(), bytes.size(), component_type, type, count);
    if (normalized) json["accessors"][std::size_t(index)]["normalized"] = true;
    return index;
}

int GltfBuilder::add_buffer_view(const std::vector<unsigned char>& bytes) {
    while (binary_.size() % 4 != 0) binary_.push_back(0);
    const std::size_t offset = binary_.size();
    binary_.insert(binary_.end(), bytes.begin(), bytes.end());
    json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
    return int(json["bufferViews"].size() - 1);
}

int GltfBuilder::add_vec3(const std::vector<glm::vec3>& values) {
    return add_accessor(values.data(), values.size() * sizeof(glm::vec3), gl_float, "VEC3", values.size());
}

int GltfBuilder::add_vec2(const std::vector<glm::vec2>& values) {
    return add_accessor(values.data(), values.size() * sizeof(glm::vec2), gl_float, "VEC2", values.size());
}

int GltfBuilder::add_floats(const std::vector<float>& values, const char* type) {
    const std::string name = type;
    const std::size_t width = name == "SCALAR" ? 1 : name == "VEC2" ? 2 : name == "VEC3" ? 3 : name == "VEC4" ? 4
                              : name == "MAT4" ? 16 : 0;
    return add_accessor(values.data(), values.size() * sizeof(float), gl_float, type, width ? values.size() / width : 0);
}

int GltfBuilder::add_key_times(const std::vector<float>& times) {
    const int accessor = add_floats(times, "SCALAR");
    json["accessors"][std::size_t(accessor)]["min"] = {*std::min_element(times.begin(), times.end())};
    json["accessors"][std::size_t(accessor)]["max"] = {*std::max_element(times.begin(), times.end())};
    return accessor;
}

int GltfBuilder::add_indices(const std::vector<std::uint32_t>& indices, int component_type) {
    std::vector<unsigned char> bytes;
    for (std::uint32_t index : indices) {
        const std::size_t size = component_type == gl_unsigned_byte ? 1 : component_type == gl_unsigned_short ? 2 : 4;
        for (std::size_t b = 0; b < size; ++b) bytes.push_back(static_cast<unsigned char>(index >> (8 * b)));
    }
    return add_accessor(bytes.data(), bytes.size(), component_type, "SCALAR", indices.size());
}

int GltfBuilder::add_mesh(int positions, int normals, int indices, int material) {
    nlohmann::json primitive = {{"attributes", {{"POSITION", positions}}}};
    if (normals >= 0) primitive["attributes"]["NORMAL"] = normals;
    if (indices >= 0) primitive["indices"] = indices;
    if (material >= 0) primitive["material"] = material;
    json["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    return int(json["meshes"].size() - 1);
}

int GltfBuilder::add_node(nlohmann::json node, bool root) {
    json["nodes"].push_back(std::move(node));
    const int index = int(json["nodes"].size() - 1);
    if (root) json["scenes"][0]["nodes"].push_back(index);
    return index;
}

int GltfBuilder::add_child_node(int parent, nlohmann::json node) {
    const int index = add_node(std::move(node), false);
    json["nodes"][std::size_t(parent)]["children"].push_back(index);
    return index;
}

int GltfBuilder::add_material(nlohmann::json material) {
    json["materials"].push_back(std::move(material));
    return int(json["materials"].size() - 1);
}

int GltfBuilder::add_triangle_mesh(int material) {
    const int positions = add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int normals = add_vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int indices = add_indices({0, 1, 2}, gl_unsigned_short);
    return add_mesh(positions, normals, indices, material);
}

std::filesystem::path GltfBuilder::write_gltf(const std::filesystem::path& file) const {
    nlohmann::json document = json;
    if (!binary_.empty() && !document.contains("buffers")) {
        document["buffers"] = {{{"byteLength", binary_.size()},
                                {"uri", "data:application/octet-stream;base64," + base64_encode(binary_)}}};
        for (const auto& buffer : extra_buffers) document["buffers"].push_back(buffer);
    }
    std::ofstream(file, std::ios::binary) << document.dump(2);
    return file;
}

std::vector<unsigned char> GltfBuilder::glb_bytes() const {
    nlohmann::json document = json;
    std::vector<unsigned char> bin = binary_;
    if (!bin.empty() && !document.contains("buffers")) {
        document["buffers"] = {{{"byteLength", bin.size()}}};
        for (const auto& buffer : extra_buffers) document["buffers"].push_back(buffer);
    }
    std::string text = document.dump();
    while (text.size() % 4 != 0) text.push_back(' ');
    while (bin.size() % 4 != 0) bin.push_back(0);

    std::vector<unsigned char> glb;
    const auto put_u32 = [&glb](std::uint32_t v) {
        for (int b = 0; b < 4; ++b) glb.push_back(static_cast<unsigned char>(v >> (8 * b)));
    };
    const std::uint32_t total = std::uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size()));
    put_u32(0x46546C67);  // "glTF"
    put_u32(2);
    put_u32(total);
    put_u32(std::uint32_t(text.size()));
    put_u32(0x4E4F534A);  // "JSON"
    glb.insert(glb.end(), text.begin(), text.end());
    if (!bin.empty()) {
        put_u32(std::uint32_t(bin.size()));
        put_u32(0x004E4942);  // "BIN\0"
        glb.insert(glb.end(), bin.begin(), bin.end());
    }
    return glb;
}

std::filesystem::path GltfBuilder::write_glb(const std::filesystem::path& file) const {
    const auto bytes = glb_bytes();
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return file;
}

std::filesystem::path fresh_test_directory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto directory = std::filesystem::temp_directory_path() / "xilight_scene_tests" /
                           (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
    return directory;
}

GltfBuilder triangle_scene() {
    GltfBuilder builder;
    builder.add_node({{"name", "triangle"}, {"mesh", builder.add_triangle_mesh()}});
    return builder;
}

}  // namespace xilight::scene::test
