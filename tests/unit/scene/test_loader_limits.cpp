// load_gltf on input built to hurt it: nesting that would overflow the
// stack, URIs naming FIFOs, a major version it cannot read, instancing that
// would exhaust memory; and load_gltf_from_memory, which the fuzzer uses.
#include "gltf_builder.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <iterator>

namespace xilight::scene {
namespace {

using test::expect_scene_error;
using test::GltfBuilder;
using test::triangle_scene;

std::vector<unsigned char> bytes_of(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(LoaderLimits, FromMemoryLoadsWhatTheFileLoads) {
    const auto file = triangle_scene().write_glb(test::fresh_test_directory() / "triangle.glb");
    const Scene from_file = load_gltf(file);
    const Scene from_memory = load_gltf_from_memory(bytes_of(file), file);
    ASSERT_EQ(from_memory.primitives.size(), from_file.primitives.size());
    EXPECT_EQ(from_memory.primitives[0].indices, from_file.primitives[0].indices);
    EXPECT_EQ(from_memory.bounds.max, from_file.bounds.max);
    EXPECT_EQ(from_memory.source, file);
}

TEST(LoaderLimits, DeepNestingIsRefusedBeforeParsing) {
    std::string json = triangle_scene().json.dump();
    json.insert(1, "\"extras\": " + std::string(100000, '[') + std::string(100000, ']') + ", ");
    const auto file = test::fresh_test_directory() / "deep.gltf";
    std::ofstream(file) << json;
    expect_scene_error(file, {"the JSON nests deeper than 256 levels"});
}

TEST(LoaderLimits, BracketsInsideStringsAreNotNesting) {
    GltfBuilder builder = triangle_scene();
    builder.json["asset"]["extras"] = std::string(1000, '[');
    EXPECT_NO_THROW(load_gltf(builder.write_gltf(test::fresh_test_directory() / "strings.gltf")));
}

TEST(LoaderLimits, BufferUriNamingAFifoFailsWithoutBlocking) {
    const auto dir = test::fresh_test_directory();
    ASSERT_EQ(::mkfifo((dir / "fifo.bin").c_str(), 0600), 0);
    GltfBuilder builder = triangle_scene();
    builder.json["buffers"] = {{{"byteLength", 80}, {"uri", "fifo.bin"}}};
    expect_scene_error(builder.write_gltf(dir / "fifo.gltf"), {"not a regular file"});
}

TEST(LoaderLimits, OnlyGltf2CanBeRead) {
    GltfBuilder builder = triangle_scene();
    builder.json["asset"]["version"] = "3.0";
    expect_scene_error(builder.write_gltf(test::fresh_test_directory() / "v3.gltf"),
                       {"asset.version is '3.0'; only glTF 2.x files can be read"});
}

TEST(LoaderLimits, InstancingBeyondTheVertexBudgetFailsBeforeReading) {
    GltfBuilder builder;
    std::vector<glm::vec3> positions(999);
    for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = glm::vec3(float(i), float(i % 7), 0.0f);
    const int mesh = builder.add_mesh(builder.add_vec3(positions));
    for (std::size_t n = 0; n * positions.size() <= max_scene_vertices; ++n) builder.add_node({{"mesh", mesh}});
    expect_scene_error(builder.write_gltf(test::fresh_test_directory() / "bomb.gltf"),
                       {"vertices once its nodes are instanced"});
}

}  // namespace
}  // namespace xilight::scene
