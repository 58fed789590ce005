// KHR_mesh_quantization: integer vertex attributes, normalized or not, read
// as glTF defines them; without the extension they are an error that names it.
#include "gltf_builder.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

namespace xilight::scene {
namespace {

using test::GltfBuilder;

constexpr int gl_byte = 5120;
constexpr int gl_short = 5122;

Scene load(const GltfBuilder& builder) { return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf")); }

// Little-endian 16-bit components, each element padded to 8 bytes (byteStride 8).
std::vector<unsigned char> padded_shorts(const std::vector<std::array<int, 3>>& elements) {
    std::vector<unsigned char> bytes;
    for (const auto& e : elements) {
        for (int c = 0; c < 4; ++c) {
            const auto v = static_cast<std::uint16_t>(c < 3 ? e[std::size_t(c)] : 0);
            bytes.push_back(static_cast<unsigned char>(v & 0xff));
            bytes.push_back(static_cast<unsigned char>(v >> 8));
        }
    }
    return bytes;
}

// Signed bytes, each element padded to 4 bytes (byteStride 4).
std::vector<unsigned char> padded_bytes(const std::vector<std::array<int, 3>>& elements) {
    std::vector<unsigned char> bytes;
    for (const auto& e : elements) {
        for (int c = 0; c < 4; ++c) bytes.push_back(static_cast<unsigned char>(static_cast<std::int8_t>(c < 3 ? e[std::size_t(c)] : 0)));
    }
    return bytes;
}

// The unit triangle stored as unsigned shorts 0 and 2 under a node scaled by
// one half, with normals as normalized signed bytes.
GltfBuilder quantized_triangle(bool declare_extension) {
    GltfBuilder builder;
    const int positions = builder.add_raw_accessor(padded_shorts({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}),
                                                   test::gl_unsigned_short, "VEC3", 3, false);
    const int normals = builder.add_raw_accessor(padded_bytes({{0, 0, 127}, {0, 0, 127}, {0, -128, 127}}), gl_byte, "VEC3", 3, true);
    builder.json["bufferViews"][builder.json["accessors"][std::size_t(positions)]["bufferView"].get<std::size_t>()]["byteStride"] = 8;
    builder.json["bufferViews"][builder.json["accessors"][std::size_t(normals)]["bufferView"].get<std::size_t>()]["byteStride"] = 4;
    builder.add_node({{"mesh", builder.add_mesh(positions, normals)}, {"scale", {0.5, 0.5, 0.5}}});
    if (declare_extension) {
        builder.json["extensionsUsed"] = {"KHR_mesh_quantization"};
        builder.json["extensionsRequired"] = {"KHR_mesh_quantization"};
    }
    return builder;
}

TEST(LoaderQuantization, IntegerPositionsAndNormalizedNormalsAreRead) {
    const Scene scene = load(quantized_triangle(true));
    ASSERT_EQ(scene.primitives.size(), 1u);
    const auto& v = scene.primitives[0].vertices;
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(v[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(v[2].position, glm::vec3(0, 1, 0));
    EXPECT_EQ(v[0].normal, glm::vec3(0, 0, 1));
    // -128 clamps to -1: (0, -1, 1) normalized.
    EXPECT_NEAR(v[2].normal.y, -std::sqrt(0.5f), 1e-6f);
    EXPECT_FALSE(test::has_warning(scene, "extension")) << test::all_warnings(scene);
}

TEST(LoaderQuantization, IntegerTextureCoordinatesMayBeUnnormalized) {
    GltfBuilder builder = quantized_triangle(true);
    const int uv = builder.add_raw_accessor({0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0}, gl_short, "VEC2", 3, false);
    builder.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
    const Scene scene = load(builder);
    EXPECT_EQ(scene.primitives[0].vertices[1].uv0, glm::vec2(1, 0));
    EXPECT_EQ(scene.primitives[0].vertices[2].uv0, glm::vec2(0, 1));
}

TEST(LoaderQuantization, WithoutTheExtensionIntegerPositionsAreAnErrorNamingIt) {
    test::expect_scene_error(quantized_triangle(false).write_gltf(test::fresh_test_directory() / "plain.gltf"),
                             {"POSITION of mesh 0 primitive 0", "component type unsigned short (5123), expected float (5126)",
                              "(others need KHR_mesh_quantization)"});
}

}  // namespace
}  // namespace xilight::scene
