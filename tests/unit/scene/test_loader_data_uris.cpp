// Data URIs are case-insensitive up to their comma (RFC 2397, with MIME's media
// types and RFC 3986's scheme); tinygltf took other spellings than its
// lower-case ones for file names and refused them with "File not found".
#include "gltf_builder.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace xilight::scene {
namespace {

using test::GltfBuilder;

// The triangle scene, written with `header` in place of its buffer's
// "data:application/octet-stream;base64,".
std::filesystem::path triangle_with_buffer_header(const std::string& header) {
    const auto file = test::triangle_scene().write_gltf(test::fresh_test_directory() / "scene.gltf");
    nlohmann::json document = nlohmann::json::parse(std::ifstream(file));
    const std::string uri = document["buffers"][0]["uri"];
    document["buffers"][0]["uri"] = header + uri.substr(uri.find(',') + 1);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << document.dump();
    return file;
}

TEST(LoaderDataUris, ABufferDataUriLoadsInAnyLetterCase) {
    const Scene reference = load_gltf(test::triangle_scene().write_gltf(test::fresh_test_directory() / "lower.gltf"));
    for (const std::string header :
         {"DATA:APPLICATION/OCTET-STREAM;BASE64,", "data:Application/Octet-Stream;base64,",
          "Data:application/gltf-buffer;Base64,", "data:application/octet-stream;base64,"}) {
        const auto file = triangle_with_buffer_header(header);
        try {
            const Scene scene = load_gltf(file);
            ASSERT_EQ(scene.primitives.size(), 1u) << header;
            // The payload keeps its case: base64 is case-sensitive.
            EXPECT_EQ(scene.primitives[0].indices, reference.primitives[0].indices) << header;
            EXPECT_EQ(scene.bounds.min, reference.bounds.min) << header;
            EXPECT_EQ(scene.bounds.max, reference.bounds.max) << header;
        } catch (const SceneError& error) {
            ADD_FAILURE() << header << ": " << error.what();
        }
    }
}

TEST(LoaderDataUris, AnImageDataUriInUpperCaseIsNotTakenForAFileName) {
    GltfBuilder builder = test::triangle_scene();
    builder.json["images"] = {{{"uri", "DATA:IMAGE/PNG;BASE64,bm90IGEgcG5n"}}};
    // In a .glb, whose JSON chunk starts 20 bytes into the file.
    const Scene scene = load_gltf(builder.write_glb(test::fresh_test_directory() / "image.glb"));
    EXPECT_FALSE(test::has_warning(scene, "not found")) << test::all_warnings(scene);
    EXPECT_FALSE(test::has_warning(scene, "DATA:")) << test::all_warnings(scene);
}

TEST(LoaderDataUris, OnlyUriMembersAreLowered) {
    GltfBuilder builder = test::triangle_scene();
    builder.json["materials"] = {{{"name", "DATA:Grey,Matte"}, {"extras", {{"note", "uri"}, {"URI", "DATA:X,Y"}}}}};
    builder.json["meshes"][0]["primitives"][0]["material"] = 0;
    const Scene scene = load_gltf(builder.write_gltf(test::fresh_test_directory() / "names.gltf"));
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "DATA:Grey,Matte");
}

}  // namespace
}  // namespace xilight::scene
