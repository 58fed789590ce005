// EXT_meshopt_compression: buffer views compressed with libmeshoptimizer's
// encoders (in the test) load as the same mesh uncompressed, in .gltf and
// .glb, with a fallback buffer that holds no data, with the octahedral filter
// on quantized normals and as index sequences; malformed extensions and data
// fail naming the view.
#include "gltf_builder.hpp"
#include "scene/scene.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <tuple>

namespace xilight::scene {
namespace {

using test::GltfBuilder;

// A 6 x 6 grid of quads in the z = 0 plane, facing +z.
struct Grid {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;

    Grid() {
        constexpr int n = 6;
        for (int y = 0; y <= n; ++y) {
            for (int x = 0; x <= n; ++x) positions.push_back({float(x) / n, float(y) / n + 0.01f * float(x * x), 0.0f});
        }
        for (int y = 0; y < n; ++y) {
            for (int x = 0; x < n; ++x) {
                const std::uint32_t a = std::uint32_t(y * (n + 1) + x), b = a + 1, c = a + n + 1, d = c + 1;
                indices.insert(indices.end(), {a, b, d, a, d, c});
            }
        }
    }
};

template <typename T>
std::vector<unsigned char> bytes_of(const std::vector<T>& values) {
    std::vector<unsigned char> bytes(values.size() * sizeof(T));
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

// Compresses `raw` (count elements of `stride` bytes) into buffer 0 and adds a
// view of it, uncompressed in fallback buffer 1; returns the view.
int add_compressed_view(GltfBuilder& builder, const std::vector<unsigned char>& raw, std::size_t count,
                        std::size_t stride, const std::string& mode, const std::string& filter = "NONE") {
    std::vector<unsigned char> compressed;
    if (mode == "ATTRIBUTES") {
        compressed.resize(meshopt_encodeVertexBufferBound(count, stride));
        compressed.resize(meshopt_encodeVertexBuffer(compressed.data(), compressed.size(), raw.data(), count, stride));
    } else {
        std::vector<unsigned int> indices(count);
        for (std::size_t i = 0; i < count; ++i) {
            indices[i] = stride == 2 ? std::uint32_t(raw[2 * i] | raw[2 * i + 1] << 8)
                                     : std::uint32_t(raw[4 * i] | raw[4 * i + 1] << 8 | raw[4 * i + 2] << 16);
        }
        const std::size_t bound = mode == "TRIANGLES" ? meshopt_encodeIndexBufferBound(count, 65536)
                                                      : meshopt_encodeIndexSequenceBound(count, 65536);
        compressed.resize(bound);
        compressed.resize(mode == "TRIANGLES"
                              ? meshopt_encodeIndexBuffer(compressed.data(), compressed.size(), indices.data(), count)
                              : meshopt_encodeIndexSequence(compressed.data(), compressed.size(), indices.data(), count));
    }
    const int compressed_view = builder.add_buffer_view(compressed);
    const std::size_t offset = builder.json["bufferViews"][compressed_view]["byteOffset"];
    if (builder.extra_buffers.empty()) {
        builder.extra_buffers.push_back({{"byteLength", 0}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    }
    nlohmann::json& fallback = builder.extra_buffers[0];
    const std::size_t fallback_offset = fallback["byteLength"];
    fallback["byteLength"] = fallback_offset + raw.size();
    nlohmann::json view = {{"buffer", 1},
                           {"byteOffset", fallback_offset},
                           {"byteLength", raw.size()},
                           {"extensions",
                            {{"EXT_meshopt_compression",
                              {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", compressed.size()},
                               {"byteStride", stride}, {"count", count}, {"mode", mode}, {"filter", filter}}}}}};
    if (mode == "ATTRIBUTES") view["byteStride"] = stride;
    builder.json["bufferViews"].push_back(view);
    return int(builder.json["bufferViews"].size() - 1);
}

int add_accessor(GltfBuilder& builder, int view, int component_type, const char* type, std::size_t count,
                 bool normalized = false) {
    nlohmann::json accessor = {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
    if (normalized) accessor["normalized"] = true;
    builder.json["accessors"].push_back(accessor);
    return int(builder.json["accessors"].size() - 1);
}

// The grid, its positions and indices compressed; `index_mode` TRIANGLES or INDICES.
GltfBuilder compressed_grid(const std::string& index_mode = "TRIANGLES") {
    const Grid grid;
    GltfBuilder builder;
    builder.json["extensionsUsed"] = {"EXT_meshopt_compression"};
    builder.json["extensionsRequired"] = {"EXT_meshopt_compression"};
    const int positions = add_accessor(builder, add_compressed_view(builder, bytes_of(grid.positions), grid.positions.size(),
                                                                    sizeof(glm::vec3), "ATTRIBUTES"),
                                       test::gl_float, "VEC3", grid.positions.size());
    std::vector<std::uint16_t> indices(grid.indices.begin(), grid.indices.end());
    const int index_accessor =
        add_accessor(builder, add_compressed_view(builder, bytes_of(indices), indices.size(), 2, index_mode),
                     test::gl_unsigned_short, "SCALAR", indices.size());
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, index_accessor)}});
    return builder;
}

Scene plain_grid() {
    const Grid grid;
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_mesh(builder.add_vec3(grid.positions), -1,
                                                builder.add_indices(grid.indices, test::gl_unsigned_short))}});
    return load_gltf(builder.write_gltf(test::fresh_test_directory() / "plain.gltf"));
}

// The triangles' corners, each triangle turned to start at its least corner
// (the index codec may rotate a triangle, keeping its winding), sorted.
std::vector<std::array<float, 9>> triangles_of(const Primitive& primitive) {
    std::vector<std::array<float, 9>> triangles;
    for (std::size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        std::array<glm::vec3, 3> corners;
        for (std::size_t k = 0; k < 3; ++k) corners[k] = primitive.vertices[primitive.indices[i + k]].position;
        auto less = [](const glm::vec3& a, const glm::vec3& b) {
            return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
        };
        std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end(), less), corners.end());
        std::array<float, 9> flat;
        for (std::size_t k = 0; k < 9; ++k) flat[k] = corners[k / 3][int(k % 3)];
        triangles.push_back(flat);
    }
    std::sort(triangles.begin(), triangles.end());
    return triangles;
}

void expect_same_mesh(const Scene& actual, const Scene& expected) {
    ASSERT_EQ(actual.primitives.size(), 1u);
    EXPECT_EQ(triangles_of(actual.primitives[0]), triangles_of(expected.primitives[0]));
}

TEST(LoaderMeshopt, CompressedViewsLoadAsTheMeshUncompressed) {
    const GltfBuilder builder = compressed_grid();
    const std::filesystem::path dir = test::fresh_test_directory();
    const Scene from_gltf = load_gltf(builder.write_gltf(dir / "grid.gltf"));
    expect_same_mesh(from_gltf, plain_grid());
    EXPECT_FALSE(test::has_warning(from_gltf, "meshopt")) << test::all_warnings(from_gltf);
    expect_same_mesh(load_gltf(builder.write_glb(dir / "grid.glb")), plain_grid());
    expect_same_mesh(load_gltf(compressed_grid("INDICES").write_gltf(dir / "sequence.gltf")), plain_grid());
}

TEST(LoaderMeshopt, OctahedralFilterDecodesQuantizedNormals) {
    GltfBuilder builder = compressed_grid();
    builder.json["extensionsUsed"].push_back("KHR_mesh_quantization");
    const Grid grid;
    // Normals leaning differently at each vertex, unit length, as 8-bit octahedral.
    std::vector<float> normals;
    for (std::size_t v = 0; v < grid.positions.size(); ++v) {
        const glm::vec3 n = glm::normalize(glm::vec3(std::sin(float(v)), std::cos(float(v)) * 0.5f, 1.0f));
        normals.insert(normals.end(), {n.x, n.y, n.z, 0.0f});
    }
    std::vector<unsigned char> encoded(grid.positions.size() * 4);
    meshopt_encodeFilterOct(encoded.data(), grid.positions.size(), 4, 8, normals.data());
    const int view = add_compressed_view(builder, encoded, grid.positions.size(), 4, "ATTRIBUTES", "OCTAHEDRAL");
    const int accessor = add_accessor(builder, view, 5120, "VEC3", grid.positions.size(), true);  // normalized bytes
    builder.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = accessor;
    const Scene scene = load_gltf(builder.write_gltf(test::fresh_test_directory() / "normals.gltf"));
    const auto& vertices = scene.primitives.at(0).vertices;
    ASSERT_EQ(vertices.size(), grid.positions.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        const glm::vec3 expected(normals[4 * v], normals[4 * v + 1], normals[4 * v + 2]);
        // 8 bits an octahedral coordinate: about 1.5 degrees.
        EXPECT_GT(glm::dot(vertices[v].normal, expected), std::cos(glm::radians(2.0f))) << v;
    }
}

void expect_error(const GltfBuilder& builder, const std::string& fragment) {
    const std::filesystem::path file = builder.write_gltf(test::fresh_test_directory() / "broken.gltf");
    try {
        load_gltf(file);
        ADD_FAILURE() << "no error; expected one mentioning: " << fragment;
    } catch (const SceneError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
}

nlohmann::json& extension_of(GltfBuilder& builder, int view) {
    return builder.json["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
}

TEST(LoaderMeshopt, MalformedExtensionsAndDataFailNamingTheView) {
    // The grid's compressed views are buffer views 1 (positions) and 3 (indices).
    GltfBuilder mode = compressed_grid();
    extension_of(mode, 1)["mode"] = "STRIPS";
    expect_error(mode, "buffer view 1's EXT_meshopt_compression has mode 'STRIPS'; the extension defines ATTRIBUTES, "
                       "TRIANGLES and INDICES");
    GltfBuilder stride = compressed_grid();
    extension_of(stride, 3)["byteStride"] = 3;
    expect_error(stride, "has byteStride 3; TRIANGLES takes 2 or 4");
    GltfBuilder filter = compressed_grid();
    extension_of(filter, 3)["filter"] = "OCTAHEDRAL";
    expect_error(filter, "has filter OCTAHEDRAL, which only ATTRIBUTES may have");
    GltfBuilder truncated = compressed_grid();
    extension_of(truncated, 1)["byteLength"] = extension_of(truncated, 1)["byteLength"].get<int>() - 8;
    expect_error(truncated, "buffer view 1's EXT_meshopt_compression: the meshopt decoder refused");
    GltfBuilder huge = compressed_grid();
    extension_of(huge, 1)["count"] = 1u << 30;
    expect_error(huge, "more than the meshopt codecs can hold");
    GltfBuilder lacking = compressed_grid();
    extension_of(lacking, 1).erase("count");
    expect_error(lacking, "buffer view 1's EXT_meshopt_compression lacks count");
    // An accessor that reads the fallback buffer itself, which holds no data.
    GltfBuilder uncompressed = compressed_grid();
    uncompressed.json["bufferViews"][3].erase("extensions");
    expect_error(uncompressed, "buffer view 3 reads buffer 1, an EXT_meshopt_compression fallback that holds no data, "
                               "uncompressed");
}

}  // namespace
}  // namespace xilight::scene
