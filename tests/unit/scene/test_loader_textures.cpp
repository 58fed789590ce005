// The loader's textures: images embedded, in a GLB's buffer and beside the
// file, decoded; samplers, texture coordinate sets, KHR_texture_transform,
// vertex colours and alpha modes; and images that cannot be used.
#include "gltf_builder.hpp"
#include "scene_test_support.hpp"
#include "test_png.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace xilight::scene::test {
namespace {

// 2 x 2 pixels, each different: red, green / blue, grey (rows top to bottom).
const std::vector<std::uint8_t> pixels{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 100, 100, 100, 255};

std::string data_uri(const std::vector<unsigned char>& png) { return "data:image/png;base64," + base64_encode(png); }

// A triangle with TEXCOORD_0 whose material samples image 0 through texture 0.
GltfBuilder textured_triangle(nlohmann::json image, nlohmann::json texture_info = {{"index", 0}}) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int uv = builder.add_vec2({{0, 1}, {1, 1}, {0, 0}});
    const int material =
        builder.add_material({{"pbrMetallicRoughness", {{"baseColorTexture", texture_info}, {"metallicFactor", 0.0}}}});
    const int mesh = builder.add_mesh(positions, -1, -1, material);
    builder.json["meshes"][std::size_t(mesh)]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
    builder.add_node({{"mesh", mesh}});
    builder.json["images"] = nlohmann::json::array({image});
    builder.json["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33648}}};
    builder.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
    return builder;
}

Scene load_gltf_of(const GltfBuilder& builder, const std::string& name = "scene.gltf") {
    return load_gltf(builder.write_gltf(fresh_test_directory() / name));
}

void expect_pixels(const Scene& scene) {
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.images[0].width, 2u);
    EXPECT_EQ(scene.images[0].height, 2u);
    EXPECT_EQ(scene.images[0].rgba, pixels);
}

// issue_3269/texcoord_crash.gltf of assimp-testmodels: no silent drop.
TEST(LoaderTextures, ATextureReadingACoordinateSetThePrimitiveLacksIsWarnedAbout) {
    GltfBuilder builder = textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}}, {{"index", 0}, {"texCoord", 1}});
    const Scene scene = load_gltf_of(builder);
    EXPECT_TRUE(has_warning(scene, "mesh 0 primitive 0: the baseColorTexture of material 0 reads TEXCOORD_1, which the "
                                   "primitive lacks"))
        << all_warnings(scene);
    EXPECT_FALSE(has_warning(load_gltf_of(textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}})), "lacks"));
}

// The material extensions' textures: the clear coat's strength and roughness
// (with their coordinate set and transform), the sheen's colour and roughness,
// the specular strength and colour, the clear coat's normal texture with its
// scale are read; the image is decoded once for every use.
TEST(LoaderTextures, MaterialExtensionTexturesAreRead) {
    GltfBuilder builder = textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}});
    builder.json["materials"][0]["name"] = "lacquer";
    const nlohmann::json texture = {{"index", 0}};
    builder.json["materials"][0]["extensions"] = {
        {"KHR_materials_clearcoat",
         {{"clearcoatFactor", 0.75},
          {"clearcoatRoughnessFactor", 0.25},
          {"clearcoatTexture", texture},
          {"clearcoatRoughnessTexture",
           {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2.0, 2.0}}}}}}}},
          {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}},
        {"KHR_materials_sheen",
         {{"sheenColorFactor", {1.0, 1.0, 1.0}}, {"sheenColorTexture", texture}, {"sheenRoughnessTexture", texture}}},
        {"KHR_materials_specular", {{"specularTexture", texture}, {"specularColorTexture", {{"index", 0}, {"texCoord", 1}}}}}};
    builder.json["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_materials_sheen", "KHR_materials_specular",
                                      "KHR_texture_transform"};
    const Scene scene = load_gltf_of(builder);
    const Material& lacquer = scene.materials.at(0);
    EXPECT_EQ(lacquer.clearcoat, 0.75f);
    EXPECT_EQ(lacquer.clearcoat_roughness, 0.25f);
    for (const TextureRef* ref : {&lacquer.clearcoat_texture, &lacquer.clearcoat_roughness_texture,
                                  &lacquer.sheen_color_texture, &lacquer.sheen_roughness_texture,
                                  &lacquer.specular_texture, &lacquer.specular_color_texture,
                                  &lacquer.clearcoat_normal_texture}) {
        EXPECT_EQ(ref->texture, 0);
    }
    EXPECT_EQ(lacquer.clearcoat_roughness_texture.transform[0][0], 2.0f);
    EXPECT_EQ(lacquer.clearcoat_texture.transform[0][0], 1.0f);
    EXPECT_EQ(lacquer.specular_color_texture.texcoord, 1u);
    EXPECT_FALSE(lacquer.is_lambertian()) << "a specular texture is a lobe";
    EXPECT_EQ(lacquer.clearcoat_normal_scale, 0.5f);
    EXPECT_FALSE(has_warning(scene, "is not read")) << all_warnings(scene);
    expect_pixels(scene);

    builder.json["materials"][0]["extensions"]["KHR_materials_clearcoat"]["clearcoatTexture"]["index"] = 3;
    try {
        load_gltf_of(builder);
        ADD_FAILURE() << "expected a SceneError";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("material 0 'lacquer' clearcoatTexture refers to texture 3, but the file has 1 "
                                             "textures"),
                  std::string::npos)
            << e.what();
    }
}

TEST(LoaderTextures, EmbeddedImageIsDecodedWithItsSampler) {
    const Scene scene = load_gltf_of(textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}}));
    expect_pixels(scene);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].mag_filter, 9728);
    EXPECT_EQ(scene.textures[0].min_filter, 9987);
    EXPECT_EQ(scene.textures[0].wrap_s, 33071);
    EXPECT_EQ(scene.textures[0].wrap_t, 33648);
    const Material& material = scene.materials[0];
    EXPECT_EQ(material.base_color_texture.texture, 0);
    EXPECT_EQ(material.base_color_texture.texcoord, 0u);
    EXPECT_TRUE(material.is_textured());
    EXPECT_TRUE(material.is_lambertian()) << "a base colour texture keeps the Lambertian path";
    EXPECT_FALSE(has_warning(scene, "texture")) << all_warnings(scene);
    const Vertex& corner = scene.primitives[0].vertices[2];
    EXPECT_EQ(corner.uv0, glm::vec2(0.0f, 0.0f));
    // The mean colour the probes see: sRGB decoded, averaged.
    EXPECT_NEAR(scene.images[0].mean_linear_color.r, (1.0f + 0.127438f) / 4.0f, 1e-4f);
}

TEST(LoaderTextures, ImageInTheGlbBufferIsDecoded) {
    GltfBuilder builder = textured_triangle({});
    builder.json["images"] = {{{"bufferView", builder.add_buffer_view(encode_png(2, 2, pixels))}, {"mimeType", "image/png"}}};
    const auto file = builder.write_glb(fresh_test_directory() / "scene.glb");
    expect_pixels(load_gltf(file));
}

TEST(LoaderTextures, ExternalImageBesideTheFileIsDecoded) {
    const auto dir = fresh_test_directory();
    const auto png = encode_png(2, 2, pixels);
    std::ofstream(dir / "pattern.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), long(png.size()));
    expect_pixels(load_gltf(textured_triangle({{"uri", "pattern.png"}}).write_gltf(dir / "scene.gltf")));
}

TEST(LoaderTextures, TextureTransformIsTranslationRotationScale) {
    const nlohmann::json info = {{"index", 0},
                                 {"extensions",
                                  {{"KHR_texture_transform",
                                    {{"offset", {0.5, 0.25}}, {"rotation", 1.5707963267948966}, {"scale", {2.0, 3.0}}}}}}};
    GltfBuilder builder = textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}}, info);
    builder.json["extensionsUsed"] = {"KHR_texture_transform"};
    builder.json["extensionsRequired"] = {"KHR_texture_transform"};
    const Scene scene = load_gltf_of(builder);
    const glm::mat3 m = scene.materials[0].base_color_texture.transform;
    // uv (1, 0): scaled (2, 0), rotated a quarter turn with the extension's
    // matrix (u' = cos u + sin v, v' = -sin u + cos v) to (0, -2), offset.
    const glm::vec3 uv = m * glm::vec3(1.0f, 0.0f, 1.0f);
    EXPECT_NEAR(uv.x, 0.5f, 1e-5f);
    EXPECT_NEAR(uv.y, 0.25f - 2.0f, 1e-5f);
    const glm::vec3 other = m * glm::vec3(0.0f, 1.0f, 1.0f);  // (0, 3) -> (3, 0)
    EXPECT_NEAR(other.x, 0.5f + 3.0f, 1e-5f);
    EXPECT_NEAR(other.y, 0.25f, 1e-5f);
}

TEST(LoaderTextures, TexcoordOneNormalizedBytesAndVertexColours) {
    GltfBuilder builder = textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}}, {{"index", 0}, {"texCoord", 1}});
    auto& attributes = builder.json["meshes"][0]["primitives"][0]["attributes"];
    // Vertex attributes align their elements to 4 bytes: a stride of 4.
    attributes["TEXCOORD_1"] =
        builder.add_raw_accessor({255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 0, 0}, gl_unsigned_byte, "VEC2", 3, true);
    builder.json["bufferViews"].back()["byteStride"] = 4;
    attributes["COLOR_0"] = builder.add_raw_accessor({255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 51, 255}, gl_unsigned_byte,
                                                     "VEC4", 3, true);
    const Scene scene = load_gltf_of(builder);
    EXPECT_EQ(scene.materials[0].base_color_texture.texcoord, 1u);
    const auto& v = scene.primitives[0].vertices;
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0].uv1, glm::vec2(1.0f, 0.0f));
    EXPECT_EQ(v[1].uv1, glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(v[0].color, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
    EXPECT_EQ(v[1].color, glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    EXPECT_NEAR(v[2].color.z, 0.2f, 1e-6f);
    EXPECT_EQ(v[2].color.w, 1.0f);
}

TEST(LoaderTextures, IntegerTexcoordsMustBeNormalized) {
    GltfBuilder builder = textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}});
    builder.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
        builder.add_raw_accessor({1, 0, 0, 0, 0, 1}, gl_unsigned_byte, "VEC2", 3, false);
    expect_scene_error(builder.write_gltf(fresh_test_directory() / "scene.gltf"),
                       {"TEXCOORD_0", "not normalized", "KHR_mesh_quantization"});
}

TEST(LoaderTextures, ThirdTexcoordSetIsIgnoredWithAWarning) {
    const Scene scene =
        load_gltf_of(textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}}, {{"index", 0}, {"texCoord", 2}}));
    EXPECT_FALSE(scene.materials[0].base_color_texture.present());
    EXPECT_TRUE(has_warning(scene, "TEXCOORD_2")) << all_warnings(scene);
}

TEST(LoaderTextures, AlphaModesAndTheirCutoff) {
    GltfBuilder builder = triangle_scene();
    builder.add_material({{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.5}}}}});
    builder.json["meshes"][0]["primitives"][0]["material"] = 0;
    const Scene scene = load_gltf_of(builder);
    EXPECT_EQ(scene.materials[0].alpha_mode, AlphaMode::mask);
    EXPECT_FLOAT_EQ(scene.materials[0].alpha_cutoff, 0.3f);
    EXPECT_FLOAT_EQ(scene.materials[0].alpha, 0.5f);
    EXPECT_FALSE(has_warning(scene, "alpha")) << all_warnings(scene);
}

TEST(LoaderTextures, TruncatedImageNamesTheFileAndTheImage) {
    auto png = encode_png(2, 2, pixels);
    png.resize(png.size() - 30);
    const auto file = textured_triangle({{"uri", data_uri(png)}, {"name", "logo"}}).write_gltf(fresh_test_directory() / "t.gltf");
    expect_scene_error(file, {"image 0 'logo'", "PNG"});
}

TEST(LoaderTextures, ImageThatIsNotPngOrJpegIsRefused) {
    const std::vector<unsigned char> gif{'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0};
    const auto file = textured_triangle({{"uri", "data:image/png;base64," + base64_encode(gif)}})
                          .write_gltf(fresh_test_directory() / "gif.gltf");
    expect_scene_error(file, {"image 0", "not a PNG or JPEG"});
}

TEST(LoaderTextures, OversizedImageIsRefusedBeforeDecoding) {
    const auto file = textured_triangle({{"uri", data_uri(png_claiming(20000, 20000))}})
                          .write_gltf(fresh_test_directory() / "huge.gltf");
    expect_scene_error(file, {"image 0", "20000 x 20000", "more than"});
}

TEST(LoaderTextures, MissingExternalImageIsAnError) {
    const auto file = textured_triangle({{"uri", "missing.png"}}).write_gltf(fresh_test_directory() / "scene.gltf");
    expect_scene_error(file, {"missing.png"});
}

TEST(LoaderTextures, SamplerEnumsOutsideGltfAreRefused) {
    GltfBuilder builder = textured_triangle({{"uri", data_uri(encode_png(2, 2, pixels))}});
    builder.json["samplers"][0]["wrapT"] = 10496;
    expect_scene_error(builder.write_gltf(fresh_test_directory() / "scene.gltf"), {"sampler 0", "wrapT 10496"});
}

TEST(LoaderTextures, UnusedBrokenImageIsNotDecoded) {
    GltfBuilder builder = triangle_scene();
    builder.json["images"] = {{{"uri", "data:image/png;base64," + base64_encode({1, 2, 3})}}};
    const Scene scene = load_gltf_of(builder);
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_TRUE(scene.images[0].rgba.empty());
}

}  // namespace
}  // namespace xilight::scene::test
