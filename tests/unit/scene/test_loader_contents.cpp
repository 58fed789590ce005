// load_gltf's FileContents: what a file holds beyond what is drawn, for
// `xilight info` (animations, skins, morph targets, cameras,
// extensions read or not), and the warning that animations are not played.
#include "gltf_builder.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace xilight::scene {
namespace {

using test::GltfBuilder;

Scene load(const GltfBuilder& builder) { return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf")); }

TEST(LoaderContents, ListsAnimationsWithTheirChannelsAndLength) {
    GltfBuilder builder;
    const int node = builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    const int short_keys = builder.add_key_times({0.0f, 0.5f});
    const int long_keys = builder.add_key_times({0.0f, 1.0f, 2.5f});
    const int moves = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    builder.json["animations"] = {
        {{"name", "slide"},
         {"samplers", {{{"input", short_keys}, {"output", moves}}, {{"input", long_keys}, {"output", moves}}}},
         {"channels",
          {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}},
           {{"sampler", 1}, {"target", {{"node", node}, {"path", "scale"}}}}}}},
        {{"samplers", {{{"input", short_keys}, {"output", moves}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}}}}};
    const Scene scene = load(builder);
    ASSERT_EQ(scene.contents.animations.size(), 2u);
    EXPECT_EQ(scene.contents.animations[0].name, "animation 0 'slide'");
    EXPECT_EQ(scene.contents.animations[0].channels, 2u);
    EXPECT_DOUBLE_EQ(scene.contents.animations[0].seconds, 2.5);  // the longer sampler's last key
    EXPECT_EQ(scene.contents.animations[1].name, "animation 1");
    EXPECT_DOUBLE_EQ(scene.contents.animations[1].seconds, 0.5);
    const bool warned = std::any_of(scene.warnings.begin(), scene.warnings.end(), [](const std::string& w) {
        return w == "animations are not played: the scene is drawn at rest (2 animations; first: animation 0 "
                    "'slide'); --time SECONDS poses it, xilight view --play plays it";
    });
    EXPECT_TRUE(warned);
}

TEST(LoaderContents, CountsNodesMeshesAndCamerasOfBothKinds) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}},
                               {{"name", "top"}, {"type", "orthographic"},
                                {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}}};
    builder.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 3.0}}});
    builder.add_node({{"camera", 1}, {"translation", {0.0, 3.0, 0.0}}});
    const Scene scene = load(builder);
    EXPECT_EQ(scene.contents.nodes, 3u);
    EXPECT_EQ(scene.contents.meshes, 1u);
    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_FALSE(scene.cameras[0].orthographic());
    EXPECT_TRUE(scene.cameras[1].orthographic());
    EXPECT_TRUE(scene.contents.animations.empty());
}

TEST(LoaderContents, SaysWhichUsedExtensionsAreNotRead) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_transmission", "VENDOR_unknown"};
    const Scene scene = load(builder);
    EXPECT_EQ(scene.contents.extensions_used.size(), 3u);
    EXPECT_EQ(scene.contents.extensions_unread, (std::vector<std::string>{"KHR_materials_transmission", "VENDOR_unknown"}));
    EXPECT_TRUE(scene.contents.extensions_required.empty());
}

}  // namespace
}  // namespace xilight::scene
