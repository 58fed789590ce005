// KHR_materials_pbrSpecularGlossiness converted to metallic-roughness: the
// conversion's fixed points (a dielectric's 4% specular, a pure metal, grey
// materials of any metalness), and the loader converting a material's
// factors, and its textures texel by texel.
#include "gltf_builder.hpp"
#include "image/image_io.hpp"
#include "scene/scene.hpp"
#include "scene/specular_glossiness.hpp"
#include "scene_test_support.hpp"
#include "test_png.hpp"

#include <gtest/gtest.h>

namespace xilight::scene {
namespace {

using test::expect_near;
using test::GltfBuilder;

TEST(SpecularGlossiness, ADielectricsFourPercentIsNotMetallic) {
    const MetallicRoughness m = to_metallic_roughness({.diffuse = {0.8f, 0.2f, 0.1f}, .alpha = 0.5f,
                                                       .specular = glm::vec3(0.04f), .glossiness = 0.25f});
    EXPECT_EQ(m.metallic, 0.0f);
    expect_near(m.base_color, {0.8f, 0.2f, 0.1f});
    EXPECT_EQ(m.alpha, 0.5f);
    EXPECT_FLOAT_EQ(m.roughness, 0.75f);
}

TEST(SpecularGlossiness, BlackDiffuseWithAColouredSpecularIsAPureMetal) {
    const glm::vec3 gold(1.0f, 0.78f, 0.34f);
    const MetallicRoughness m = to_metallic_roughness({.diffuse = glm::vec3(0.0f), .specular = gold, .glossiness = 1.0f});
    EXPECT_NEAR(m.metallic, 1.0f, 1e-5f);
    expect_near(m.base_color, gold, 1e-4f);
    EXPECT_EQ(m.roughness, 0.0f);
}

// A grey metallic-roughness material written as specular-glossiness (F0 =
// lerp(0.04, base, m); diffuse = base (1 - 0.04) (1 - m) / (1 - F0)) comes back.
TEST(SpecularGlossiness, GreyMaterialsOfAnyMetalnessComeBack) {
    for (const float base : {0.1f, 0.5f, 0.9f}) {
        for (const float metallic : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            const float f0 = 0.04f + (base - 0.04f) * metallic;
            const float diffuse = base * 0.96f * (1.0f - metallic) / (1.0f - f0);
            const MetallicRoughness m =
                to_metallic_roughness({.diffuse = glm::vec3(diffuse), .specular = glm::vec3(f0), .glossiness = 0.5f});
            EXPECT_NEAR(m.metallic, metallic, 1e-4f) << base << " " << metallic;
            expect_near(m.base_color, glm::vec3(base), 1e-4f);
        }
    }
}

Scene load(const GltfBuilder& builder) { return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf")); }

TEST(LoaderSpecularGlossiness, FactorsAreConvertedWithoutAWarning) {
    GltfBuilder builder;
    const int material = builder.add_material(
        {{"name", "plastic"},
         {"extensions", {{"KHR_materials_pbrSpecularGlossiness",
                          {{"diffuseFactor", {0.5, 0.25, 0.125, 1.0}}, {"specularFactor", {0.04, 0.04, 0.04}},
                           {"glossinessFactor", 0.75}}}}}});
    builder.json["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
    builder.add_node({{"mesh", builder.add_triangle_mesh(material)}});
    const Scene scene = load(builder);
    const Material& plastic = scene.materials.at(0);
    expect_near(plastic.base_color, {0.5f, 0.25f, 0.125f});
    EXPECT_EQ(plastic.metallic, 0.0f);
    EXPECT_FLOAT_EQ(plastic.roughness, 0.25f);
    for (const std::string& w : scene.warnings) EXPECT_EQ(w.find("Glossiness"), std::string::npos) << w;

    builder.json["materials"][0]["extensions"]["KHR_materials_pbrSpecularGlossiness"]["glossinessFactor"] = 2.0;
    EXPECT_THROW(load(builder), SceneError);
}

// A 2x1 diffuse texture (white, black) with a gold specular: the white texel
// stays a dielectric-ish bright base, the black one becomes gold metal.
TEST(LoaderSpecularGlossiness, TexturesAreConvertedTexelByTexel) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int uv = builder.add_vec2({{0, 1}, {1, 1}, {0, 0}});
    const int material = builder.add_material(
        {{"extensions", {{"KHR_materials_pbrSpecularGlossiness",
                          {{"diffuseTexture", {{"index", 0}}}, {"specularFactor", {1.0, 0.78, 0.34}}}}}}});
    const int mesh = builder.add_mesh(positions, -1, -1, material);
    builder.json["meshes"][std::size_t(mesh)]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
    builder.add_node({{"mesh", mesh}});
    const std::vector<std::uint8_t> texels = {255, 255, 255, 255, 0, 0, 0, 255};
    builder.json["images"] = {{{"uri", "data:image/png;base64," + test::base64_encode(test::encode_png(2, 1, texels))}}};
    builder.json["textures"] = {{{"source", 0}}};
    const Scene scene = load(builder);
    const Material& m = scene.materials.at(0);
    ASSERT_TRUE(m.base_color_texture.present());
    ASSERT_TRUE(m.metallic_roughness_texture.present());
    EXPECT_EQ(m.base_color, glm::vec3(1.0f));
    EXPECT_EQ(m.metallic, 1.0f);
    const Image& base = scene.images.at(scene.textures.at(std::size_t(m.base_color_texture.texture)).image);
    const Image& mr = scene.images.at(scene.textures.at(std::size_t(m.metallic_roughness_texture.texture)).image);
    ASSERT_EQ(base.width, 2u);
    ASSERT_EQ(mr.width, 2u);
    EXPECT_EQ(mr.rgba[2 + 4], 255) << "the black texel is a pure metal";
    EXPECT_EQ(mr.rgba[1], 0) << "glossiness 1 is roughness 0";
    EXPECT_EQ(base.rgba[4 + 0], 255) << "the gold metal's red";
    EXPECT_NEAR(image::srgb_decode(base.rgba[4 + 2]), 0.34f, 0.01f) << "the gold metal's blue";
}

}  // namespace
}  // namespace xilight::scene
