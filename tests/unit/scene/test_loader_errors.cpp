// load_gltf on broken files: each throws one SceneError line naming the file
// and the problem.
#include "gltf_builder.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace xilight::scene {
namespace {

using test::expect_scene_error;
using test::GltfBuilder;
using test::triangle_scene;

std::filesystem::path written(const GltfBuilder& builder) {
    return builder.write_gltf(test::fresh_test_directory() / "broken.gltf");
}

void write_bytes(const std::filesystem::path& file, const std::vector<unsigned char>& bytes) {
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

TEST(LoaderErrors, MissingFile) {
    expect_scene_error(test::fresh_test_directory() / "does_not_exist.gltf", {"cannot open file", "no such file"});
}

TEST(LoaderErrors, TruncatedJson) { expect_scene_error(test::data_file("truncated.gltf"), {"parse error"}); }

TEST(LoaderErrors, GlbCutShortOfItsDeclaredLength) {
    auto bytes = triangle_scene().glb_bytes();
    bytes.resize(bytes.size() - 16);
    const auto file = test::fresh_test_directory() / "cut.glb";
    write_bytes(file, bytes);
    expect_scene_error(file, {"truncated .glb", "the header declares"});
}

TEST(LoaderErrors, GlbBinaryChunkLongerThanTheFile) {
    auto bytes = triangle_scene().glb_bytes();
    const std::uint32_t json_length = std::uint32_t(bytes[12]) | std::uint32_t(bytes[13]) << 8 |
                                      std::uint32_t(bytes[14]) << 16 | std::uint32_t(bytes[15]) << 24;
    bytes[20 + json_length] += 64;  // the BIN chunk's length field, least significant byte
    const auto file = test::fresh_test_directory() / "long_chunk.glb";
    write_bytes(file, bytes);
    expect_scene_error(file, {"truncated .glb", "BIN chunk declares"});
}

TEST(LoaderErrors, AccessorReadsPastItsBufferView) {
    GltfBuilder builder = triangle_scene();
    builder.json["accessors"][0]["count"] = 4;
    expect_scene_error(written(builder), {"accessor 0 (POSITION of mesh 0 primitive 0)", "reads past the end of buffer view 0"});
}

TEST(LoaderErrors, AbsurdAccessorCountFailsWithoutAllocating) {
    GltfBuilder builder = triangle_scene();
    builder.json["accessors"][0]["count"] = std::uint64_t(1) << 60;
    expect_scene_error(written(builder), {"accessor 0", "reads past the end of buffer view 0"});
}

TEST(LoaderErrors, BufferViewPastItsBuffer) {
    GltfBuilder builder = triangle_scene();
    builder.json["bufferViews"][1]["byteLength"] = 4096;
    expect_scene_error(written(builder), {"buffer view 1", "extends past the end of buffer 0"});
}

TEST(LoaderErrors, IndexOutOfRange) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, builder.add_indices({0, 1, 3}, test::gl_unsigned_short))}});
    expect_scene_error(written(builder), {"index 3 at element 2 of accessor 1", "out of range", "3 vertices"});
}

TEST(LoaderErrors, PositionWithTheWrongAccessorType) {
    GltfBuilder builder;
    const int flat = builder.add_vec2({{0, 0}, {1, 0}, {0, 1}});
    builder.add_node({{"mesh", builder.add_mesh(flat)}});
    expect_scene_error(written(builder), {"accessor 0 (POSITION of mesh 0 primitive 0)", "has type VEC2, expected VEC3"});
}

TEST(LoaderErrors, PositionWithTheWrongComponentType) {
    GltfBuilder builder = triangle_scene();
    builder.json["accessors"][0]["componentType"] = test::gl_unsigned_byte;
    expect_scene_error(written(builder), {"accessor 0", "component type unsigned byte (5121), expected float (5126)"});
}

TEST(LoaderErrors, SparseAccessor) {
    GltfBuilder builder = triangle_scene();
    builder.json["accessors"][0]["sparse"] = {{"count", 1},
                                              {"indices", {{"bufferView", 2}, {"componentType", test::gl_unsigned_short}}},
                                              {"values", {{"bufferView", 1}}}};
    expect_scene_error(written(builder), {"accessor 0", "sparse accessors are not supported"});
}

TEST(LoaderErrors, MissingBufferFile) { expect_scene_error(test::data_file("missing_buffer.gltf"), {"missing.bin"}); }

TEST(LoaderErrors, RecursiveNodeHierarchy) {
    expect_scene_error(test::data_file("recursive_nodes.gltf"), {"node 1 'loop' is its own ancestor"});
}

TEST(LoaderErrors, NodeWithTwoParents) {
    GltfBuilder builder = triangle_scene();
    builder.add_node({{"children", {0}}});
    expect_scene_error(written(builder), {"node 0 'triangle' is reached twice"});
}

TEST(LoaderErrors, HierarchyDeeperThanTheCap) {
    GltfBuilder builder = triangle_scene();
    int parent = 0;
    for (int level = 0; level < 300; ++level) parent = builder.add_child_node(parent, nlohmann::json::object());
    expect_scene_error(written(builder), {"the node hierarchy is deeper than 256 levels"});
}

TEST(LoaderErrors, NoTriangles) { expect_scene_error(test::data_file("no_triangles.gltf"), {"no triangles"}); }

TEST(LoaderErrors, OnlyDegenerateTriangles) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_mesh(builder.add_vec3({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}))}});
    expect_scene_error(written(builder), {"no triangles (all 1 were degenerate)"});
}

TEST(LoaderErrors, MeshIndexOutOfRange) {
    GltfBuilder builder = triangle_scene();
    builder.json["nodes"][0]["mesh"] = 7;
    expect_scene_error(written(builder), {"node 0 'triangle' refers to mesh 7, but the file has 1 meshes"});
}

TEST(LoaderErrors, MaterialIndexOutOfRange) {
    GltfBuilder builder = triangle_scene();
    builder.json["meshes"][0]["primitives"][0]["material"] = 2;
    expect_scene_error(written(builder), {"mesh 0 primitive 0 refers to material 2, but the file has 0 materials"});
}

TEST(LoaderErrors, MalformedNodeMatrix) {
    GltfBuilder builder = triangle_scene();
    builder.json["nodes"][0]["matrix"] = {1, 0, 0, 1};
    expect_scene_error(written(builder), {"nodes[0].matrix has 4 elements, expected 16 numbers"});
}

// tinygltf skips an optional property of the wrong type without a word, and
// casts an index to int: each of these would render a different scene.
TEST(LoaderErrors, PropertiesOfTheWrongTypeAreErrors) {
    struct Case {
        const char* what;
        void (*breaks)(nlohmann::json&);
        const char* message;
    };
    const Case cases[] = {
        {"a mesh index as a string", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = "0"; },
         "nodes[0].mesh is a string, expected an index (an integer from 0 to 2147483647)"},
        {"an index of 2^32, which int would wrap to 0", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = 4294967296LL; },
         "nodes[0].mesh is 4294967296, expected an index"},
        {"a fractional index", [](nlohmann::json& j) { j["nodes"][0]["mesh"] = 0.5; },
         "nodes[0].mesh is 0.5, expected an index"},
        {"children as one number", [](nlohmann::json& j) { j["nodes"][0]["children"] = 1; },
         "nodes[0].children is 1, expected an array of indices"},
        {"a translation as a string", [](nlohmann::json& j) { j["nodes"][0]["translation"] = "up"; },
         "nodes[0].translation is a string, expected an array of 3 numbers"},
        {"a rotation with a null", [](nlohmann::json& j) { j["nodes"][0]["rotation"] = {0, 0, 0, nullptr}; },
         "nodes[0].rotation[3] is null, expected a number"},
        {"a primitive's material as a string",
         [](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["material"] = "white"; },
         "meshes[0].primitives[0].material is a string, expected an index"},
        {"a byteOffset as a string", [](nlohmann::json& j) { j["bufferViews"][0]["byteOffset"] = "12"; },
         "bufferViews[0].byteOffset is a string, expected an integer >= 0"},
        {"the default scene as a string", [](nlohmann::json& j) { j["scene"] = "0"; },
         "scene is a string, expected an index"},
        {"nodes as an object", [](nlohmann::json& j) { j["nodes"] = nlohmann::json::object(); },
         "nodes is an object, expected an array of objects"},
        {"a base colour as a word",
         [](nlohmann::json& j) { j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", "red"}}}}}; },
         "materials[0].pbrMetallicRoughness.baseColorFactor is a string, expected an array of 4 numbers"},
        {"a matrix and a translation", [](nlohmann::json& j) {
             j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
             j["nodes"][0]["translation"] = {1, 0, 0};
         },
         "nodes[0] has both a matrix and translation, rotation or scale"},
        {"a mesh without primitives", [](nlohmann::json& j) { j["meshes"][0]["primitives"] = nlohmann::json::array(); },
         "mesh 0 has no primitives"},
        {"a base colour's alpha of 7",
         [](nlohmann::json& j) { j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 7}}}}}}; },
         "material 0: baseColorFactor is outside [0, 1]"},
        {"a camera's aspect ratio of 0",
         [](nlohmann::json& j) { j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"aspectRatio", 0}}}}}; },
         "cameras[0].perspective.aspectRatio is 0, expected a number > 0"},
        {"a light's range of 0",
         [](nlohmann::json& j) { j["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"range", 0}}}; },
         "extensions.KHR_lights_punctual.lights[0].range is 0, expected a number > 0"},
        {"a light's intensity as a string",
         [](nlohmann::json& j) {
             j["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", "bright"}}};
         },
         "extensions.KHR_lights_punctual.lights[0].intensity is a string, expected a number"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        GltfBuilder builder = triangle_scene();
        c.breaks(builder.json);
        expect_scene_error(written(builder), {c.message});
    }
}

// What the check leaves alone: extras, unknown extensions and properties the
// loader does not read may hold anything.
TEST(LoaderErrors, UnreadPropertiesMayHoldAnything) {
    GltfBuilder builder = triangle_scene();
    builder.json["nodes"][0]["extras"] = {{"mesh", "not an index"}};
    builder.json["nodes"][0]["extensions"]["EXT_something"] = {{"light", "x"}};
    builder.json["nodes"][0]["weights"] = "ignored";
    EXPECT_NO_THROW(load_gltf(written(builder)));
}

TEST(LoaderErrors, UnsupportedRequiredExtension) {
    GltfBuilder builder = triangle_scene();
    builder.json["extensionsUsed"] = {"KHR_materials_transmission"};
    builder.json["extensionsRequired"] = {"KHR_materials_transmission"};
    expect_scene_error(written(builder), {"requires the glTF extension KHR_materials_transmission (transmission: the "
                                          "surfaces are drawn opaque), which xilight does not read"});
    builder.json["extensionsRequired"] = {"EXT_made_up"};
    expect_scene_error(written(builder), {"requires the glTF extension EXT_made_up (whatever it adds to the scene)"});
}

// A Draco primitive's accessors have no buffer view (tinygltf alone says "accessor[0] invalid
// bufferView"); one whose compressed bytes are not a Draco mesh fails naming the primitive.
TEST(LoaderErrors, ADracoMeshThatCannotBeDecoded) {
    GltfBuilder builder = triangle_scene();
    builder.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    builder.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    const int garbage = builder.add_buffer_view(std::vector<unsigned char>(64, 0x5a));
    nlohmann::json& primitive = builder.json["meshes"][0]["primitives"][0];
    primitive["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", garbage}, {"attributes", {{"POSITION", 0}}}};
    for (const auto& [name, index] : primitive["attributes"].items()) builder.json["accessors"][index.get<std::size_t>()].erase("bufferView");
    builder.json["accessors"][primitive["indices"].get<std::size_t>()].erase("bufferView");
    expect_scene_error(written(builder), {"primitive 0: KHR_draco_mesh_compression: the mesh cannot be decoded"});
}

TEST(LoaderErrors, ANegativeTextureIndexIsAnError) {
    GltfBuilder builder = triangle_scene();
    builder.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", -1}}}}}}};
    builder.json["meshes"][0]["primitives"][0]["material"] = 0;
    expect_scene_error(written(builder), {"materials[0].pbrMetallicRoughness.baseColorTexture.index is -1, expected an index"});
}

TEST(LoaderErrors, IndexCountNotAMultipleOfThree) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, builder.add_indices({0, 1, 2, 0}, test::gl_unsigned_byte))}});
    expect_scene_error(written(builder), {"mesh 0 primitive 0 has 4 indices, not a multiple of 3"});
}

}  // namespace
}  // namespace xilight::scene
