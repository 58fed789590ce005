// load_gltf on small files: transforms, winding, normals, indices, materials.
#include "gltf_builder.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace xilight::scene {
namespace {

using test::GltfBuilder;

constexpr float tolerance = 1e-5f;

void expect_near(glm::vec3 actual, glm::vec3 expected, float within = tolerance) {
    EXPECT_NEAR(actual.x, expected.x, within);
    EXPECT_NEAR(actual.y, expected.y, within);
    EXPECT_NEAR(actual.z, expected.z, within);
}

glm::vec3 corner(const Primitive& primitive, std::size_t triangle, int k) {
    return primitive.vertices[primitive.indices[3 * triangle + std::size_t(k)]].position;
}

glm::vec3 winding_normal(const Primitive& primitive, std::size_t triangle) {
    const glm::vec3 a = corner(primitive, triangle, 0), b = corner(primitive, triangle, 1), c = corner(primitive, triangle, 2);
    return glm::normalize(glm::cross(b - a, c - a));
}

Scene load(const GltfBuilder& builder) { return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf")); }

// glTF quaternions are x, y, z, w.
nlohmann::json rotation_about(glm::vec3 axis, float degrees) {
    const float half = glm::radians(degrees) / 2.0f;
    return {axis.x * std::sin(half), axis.y * std::sin(half), axis.z * std::sin(half), std::cos(half)};
}

TEST(LoaderTransforms, TranslationRotationScaleApplyScaleFirst) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    builder.add_node({{"mesh", mesh}, {"translation", {1, 2, 3}}, {"rotation", rotation_about({0, 0, 1}, 90)},
                      {"scale", {2, 1, 1}}});
    const Scene scene = load(builder);
    ASSERT_EQ(scene.primitives.size(), 1u);
    const Primitive& triangle = scene.primitives[0];
    expect_near(corner(triangle, 0, 0), {1, 2, 3});
    expect_near(corner(triangle, 0, 1), {1, 4, 3});  // (1,0,0) scaled to (2,0,0), turned to (0,2,0)
    expect_near(corner(triangle, 0, 2), {0, 2, 3});  // (0,1,0) turned to (-1,0,0)
    expect_near(triangle.vertices[0].normal, {0, 0, 1});
}

TEST(LoaderTransforms, ChildTransformsComposeWithTheirParents) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    const int parent = builder.add_node({{"translation", {10, 0, 0}}, {"scale", {3, 3, 3}}});
    builder.add_child_node(parent, {{"mesh", mesh}, {"translation", {0, 1, 0}}});
    const Scene scene = load(builder);
    ASSERT_EQ(scene.primitives.size(), 1u);
    expect_near(corner(scene.primitives[0], 0, 0), {10, 3, 0});
    expect_near(corner(scene.primitives[0], 0, 1), {13, 3, 0});
    expect_near(corner(scene.primitives[0], 0, 2), {10, 6, 0});
}

TEST(LoaderTransforms, MatrixIsColumnMajor) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    // +90 degrees about X (y to z), then a translation of (5, 6, 7).
    builder.add_node({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 5, 6, 7, 1}}});
    const Scene scene = load(builder);
    const Primitive& triangle = scene.primitives.at(0);
    expect_near(corner(triangle, 0, 0), {5, 6, 7});
    expect_near(corner(triangle, 0, 2), {5, 6, 8});
    expect_near(triangle.vertices[0].normal, {0, -1, 0});
}

TEST(LoaderTransforms, NormalsUseTheInverseTranspose) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 1}});
    const glm::vec3 n = glm::normalize(glm::vec3(0, -1, 1));
    const int normals = builder.add_vec3({n, n, n});
    builder.add_node({{"mesh", builder.add_mesh(positions, normals)}, {"scale", {1, 2, 1}}});
    const Scene scene = load(builder);
    const Primitive& triangle = scene.primitives.at(0);
    expect_near(triangle.vertices[0].normal, glm::normalize(glm::vec3(0, -1, 2)));
    expect_near(triangle.vertices[0].normal, winding_normal(triangle, 0));
}

TEST(LoaderTransforms, NegativeScaleFlipsTheWindingSoFrontFacesStayFront) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    builder.add_node({{"mesh", mesh}, {"scale", {-1, 1, 1}}});
    const Scene scene = load(builder);
    const Primitive& triangle = scene.primitives.at(0);
    expect_near(winding_normal(triangle, 0), {0, 0, 1});
    for (const Vertex& vertex : triangle.vertices) expect_near(vertex.normal, {0, 0, 1});
}

TEST(LoaderNormals, MissingNormalsBecomeFlatNormalsWithAWarning) {
    GltfBuilder builder;
    // Two triangles folded along the x axis, sharing two vertices.
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    const int indices = builder.add_indices({0, 1, 2, 1, 0, 3}, test::gl_unsigned_short);
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, indices)}});
    const Scene scene = load(builder);
    const Primitive& fold = scene.primitives.at(0);
    ASSERT_EQ(fold.vertices.size(), 6u);  // unshared, one normal per face
    ASSERT_EQ(fold.indices.size(), 6u);
    for (int k = 0; k < 3; ++k) expect_near(fold.vertices[fold.indices[std::size_t(k)]].normal, {0, 0, 1});
    for (int k = 3; k < 6; ++k) expect_near(fold.vertices[fold.indices[std::size_t(k)]].normal, {0, 1, 0});
    EXPECT_TRUE(test::has_warning(scene, "computed flat normals for 1 primitives without NORMAL"))
        << test::all_warnings(scene);
}

TEST(LoaderNormals, ZeroAndNaNNormalsAreRecomputedWithAWarning) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int normals = builder.add_vec3({{0, 0, 1}, {0, 0, 0}, {std::nanf(""), 0, 0}, {0, 0, 1}});
    const int indices = builder.add_indices({0, 1, 2, 0, 2, 3}, test::gl_unsigned_short);
    builder.add_node({{"mesh", builder.add_mesh(positions, normals, indices)}});
    const Scene scene = load(builder);
    const Primitive& quad = scene.primitives.at(0);
    ASSERT_EQ(quad.vertices.size(), 4u);
    for (const Vertex& vertex : quad.vertices) expect_near(vertex.normal, {0, 0, 1});
    EXPECT_TRUE(test::has_warning(scene, "recomputed 2 zero-length or NaN normals")) << test::all_warnings(scene);
}

class LoaderIndices : public ::testing::TestWithParam<int> {};

TEST_P(LoaderIndices, AreReadForEachComponentType) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int indices = builder.add_indices({0, 1, 2, 2, 3, 0}, GetParam());
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, indices)}});
    const Scene scene = load(builder);
    const Primitive& quad = scene.primitives.at(0);
    ASSERT_EQ(quad.indices.size(), 6u);
    const glm::vec3 expected[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}};
    for (std::size_t i = 0; i < 6; ++i) expect_near(quad.vertices[quad.indices[i]].position, expected[i]);
}

INSTANTIATE_TEST_SUITE_P(UnsignedByteShortInt, LoaderIndices,
                         ::testing::Values(test::gl_unsigned_byte, test::gl_unsigned_short, test::gl_unsigned_int));

// A fan of 300 vertices: indices above 255 need the wider types read right.
class LoaderWideIndices : public ::testing::TestWithParam<int> {};

TEST_P(LoaderWideIndices, ReachVerticesAbove255) {
    std::vector<glm::vec3> fan = {{0, 0, 0}};
    for (int i = 0; i < 299; ++i) {
        const float angle = float(i) / 299.0f * 1.5f * std::numbers::pi_v<float>;
        fan.push_back({std::cos(angle), std::sin(angle), 0.0f});
    }
    std::vector<std::uint32_t> indices;
    for (std::uint32_t i = 1; i + 1 < fan.size(); ++i) indices.insert(indices.end(), {0, i, i + 1});
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_mesh(builder.add_vec3(fan), -1, builder.add_indices(indices, GetParam()))}});
    const Scene scene = load(builder);
    const Primitive& primitive = scene.primitives.at(0);
    ASSERT_EQ(primitive.indices.size(), indices.size());
    expect_near(corner(primitive, 297, 2), fan[299]);
    expect_near(winding_normal(primitive, 297), {0, 0, 1});
}

INSTANTIATE_TEST_SUITE_P(UnsignedShortInt, LoaderWideIndices,
                         ::testing::Values(test::gl_unsigned_short, test::gl_unsigned_int));

TEST(LoaderIndices, NoIndicesMeansSequentialVertices) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, -1, 0}, {1, 0, 0}});
    builder.add_node({{"mesh", builder.add_mesh(positions)}});
    const Scene scene = load(builder);
    const Primitive& primitive = scene.primitives.at(0);
    ASSERT_EQ(primitive.indices.size(), 6u);
    expect_near(corner(primitive, 1, 1), {0, -1, 0});
}

TEST(LoaderTriangles, DegenerateOnesAreDroppedWithOneWarning) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}});
    // A good triangle, a repeated corner, and three collinear corners.
    const int indices = builder.add_indices({0, 1, 2, 0, 0, 1, 0, 1, 3}, test::gl_unsigned_short);
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, indices)}});
    const Scene scene = load(builder);
    ASSERT_EQ(scene.primitives.at(0).indices.size(), 3u);
    EXPECT_TRUE(test::has_warning(scene, "dropped 2 degenerate triangles")) << test::all_warnings(scene);
}

TEST(LoaderTriangles, PointsAndLinesAreSkippedWithAWarningNamingTheMode) {
    GltfBuilder builder;
    builder.add_triangle_mesh();
    nlohmann::json points = builder.json["meshes"][0]["primitives"][0];
    points["mode"] = 0;
    builder.json["meshes"][0]["primitives"].push_back(points);
    builder.add_node({{"mesh", 0}});
    const Scene scene = load(builder);
    EXPECT_EQ(scene.primitives.size(), 1u);
    EXPECT_TRUE(test::has_warning(scene, "skipped 1 primitives of points or lines, which have no surface to shade "
                                         "(first: mesh 0 primitive 1, points)"))
        << test::all_warnings(scene);
}

// A unit square as four vertices (0,0) (1,0) (0,1) (1,1), facing +Z.
GltfBuilder square(int mode, const std::vector<std::uint32_t>& order) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    const int mesh = builder.add_mesh(positions, -1, builder.add_indices(order, test::gl_unsigned_short));
    builder.json["meshes"][std::size_t(mesh)]["primitives"][0]["mode"] = mode;
    builder.add_node({{"mesh", mesh}});
    return builder;
}

TEST(LoaderTriangles, StripsAndFansBecomeTrianglesFacingTheirWinding) {
    for (const auto& [mode, order] : {std::pair{4, std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}},
                                      std::pair{5, std::vector<std::uint32_t>{0, 1, 2, 3}},   // strip
                                      std::pair{6, std::vector<std::uint32_t>{0, 1, 3, 2}}}) {  // fan
        const Scene scene = load(square(mode, order));
        ASSERT_EQ(scene.primitives.size(), 1u) << mode;
        const Primitive& p = scene.primitives[0];
        ASSERT_EQ(p.indices.size(), 6u) << mode;
        for (std::size_t t = 0; t < 2; ++t) expect_near(winding_normal(p, t), {0, 0, 1});
        EXPECT_FALSE(test::has_warning(scene, "degenerate")) << test::all_warnings(scene);
        EXPECT_EQ(scene.bounds.max, glm::vec3(1, 1, 0)) << mode;
    }
}

TEST(LoaderTriangles, AFileOfPointsOnlyFailsSayingWhy) {
    test::expect_scene_error(square(0, {0, 1, 2, 3}).write_gltf(test::fresh_test_directory() / "points.gltf"),
                             {"no triangles: its 1 primitives are points or lines", "(first: mesh 0 primitive 0, points)"});
    test::expect_scene_error(square(9, {0, 1, 2, 3}).write_gltf(test::fresh_test_directory() / "mode9.gltf"),
                             {"mesh 0 primitive 0 has mode 9, which glTF does not define"});
}

TEST(LoaderFiles, HandWrittenTriangleLoads) {
    const Scene scene = load_gltf(test::data_file("triangle.gltf"));
    ASSERT_EQ(scene.primitives.size(), 1u);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "grey");
    EXPECT_EQ(scene.materials[0].base_color, glm::vec3(0.5f));
    EXPECT_EQ(scene.materials[0].metallic, 0.0f);
    EXPECT_EQ(scene.materials[0].roughness, 1.0f);  // glTF default
    EXPECT_EQ(scene.source, test::data_file("triangle.gltf"));
    expect_near(scene.bounds.min, {0, 0, 0});
    expect_near(scene.bounds.max, {1, 1, 0});
}

TEST(LoaderFiles, GlbLoadsLikeGltf) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}, {"translation", {0, 0, 2}}});
    const Scene scene = load_gltf(builder.write_glb(test::fresh_test_directory() / "scene.glb"));
    ASSERT_EQ(scene.primitives.size(), 1u);
    expect_near(corner(scene.primitives[0], 0, 1), {1, 0, 2});
}

TEST(LoaderFiles, RootNodesAreUsedWhenThereIsNoScene) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    builder.add_node({{"mesh", mesh}});
    builder.add_node({{"mesh", mesh}, {"translation", {0, 0, 1}}});
    builder.json.erase("scene");
    builder.json.erase("scenes");
    EXPECT_EQ(load(builder).primitives.size(), 2u);
}

// What the renderer does not model changes the image, so it is never ignored
// silently: each of these loads with a warning that names it.
TEST(LoaderFiles, FeaturesTheRendererIgnoresAreWarnedAbout) {
    struct Case {
        const char* what;
        void (*adds)(GltfBuilder&, int mesh);
        const char* warning;
    };
    const Case cases[] = {
        {"a light's range",
         [](GltfBuilder& b, int) {
             b.json["extensionsUsed"] = {"KHR_lights_punctual"};
             b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"range", 2.0}}};
             b.add_node({{"translation", {0, 2, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
         },
         "light 0: range is ignored"},
        {"an extension xilight does not read",
         [](GltfBuilder& b, int) { b.json["extensionsUsed"] = {"KHR_materials_transmission", "KHR_texture_transform"}; },
         "uses the glTF extension KHR_materials_transmission, which xilight does not read; lost: transmission: the "
         "surfaces are drawn opaque"},
        {"an extension xilight does not know",
         [](GltfBuilder& b, int) { b.json["extensionsUsed"] = {"EXT_made_up"}; },
         "uses the glTF extension EXT_made_up, which xilight does not read; lost: whatever it adds to the scene"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        GltfBuilder builder;
        const int mesh = builder.add_triangle_mesh();
        builder.add_node({{"mesh", mesh}});
        c.adds(builder, mesh);
        const Scene scene = load(builder);
        EXPECT_EQ(scene.primitives.size(), 1u);
        EXPECT_TRUE(test::has_warning(scene, c.warning)) << test::all_warnings(scene);
    }
}

TEST(LoaderFiles, ExtensionsReadInFullGiveNoWarning) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength", "KHR_lights_punctual"};
    const Scene scene = load(builder);
    EXPECT_FALSE(test::has_warning(scene, "extension")) << test::all_warnings(scene);
}

TEST(LoaderMaterials, PrimitivesWithoutMaterialShareOneDefaultWhite) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    const int grey = builder.add_material({{"name", "grey"}});
    builder.add_node({{"mesh", mesh}});
    builder.add_node({{"mesh", mesh}, {"translation", {0, 0, 1}}});
    builder.add_node({{"mesh", builder.add_triangle_mesh(grey)}, {"translation", {0, 0, 2}}});
    const Scene scene = load(builder);
    ASSERT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(scene.materials[1].name, "default");
    EXPECT_EQ(scene.materials[1].base_color, glm::vec3(1.0f));
    EXPECT_EQ(scene.primitives.at(0).material, 1u);
    EXPECT_EQ(scene.primitives.at(1).material, 1u);
    EXPECT_EQ(scene.primitives.at(2).material, 0u);
}

TEST(LoaderMaterials, FactorsAndEmissiveStrengthAreRead) {
    GltfBuilder builder;
    const int material = builder.add_material(
        {{"name", "lamp"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.5, 0.75, 1.0}}, {"metallicFactor", 0.125},
                                   {"roughnessFactor", 0.5}}},
         {"doubleSided", true},
         {"emissiveFactor", {1.0, 0.5, 0.25}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}});
    builder.json["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    builder.add_node({{"mesh", builder.add_triangle_mesh(material)}});
    const Scene scene = load(builder);
    const Material& lamp = scene.materials.at(0);
    expect_near(lamp.base_color, {0.25f, 0.5f, 0.75f});
    EXPECT_EQ(lamp.metallic, 0.125f);
    EXPECT_EQ(lamp.roughness, 0.5f);
    EXPECT_TRUE(lamp.double_sided);
    expect_near(lamp.emission, {4.0f, 2.0f, 1.0f});
    EXPECT_FALSE(lamp.unlit);
}

// KHR_materials_sheen: its factors are read, and a factor outside [0, 1] is
// an error naming the material (its textures: test_loader_textures.cpp).
TEST(LoaderMaterials, SheenIsRead) {
    GltfBuilder builder;
    const int material = builder.add_material(
        {{"name", "velvet"},
         {"extensions", {{"KHR_materials_sheen", {{"sheenColorFactor", {0.9, 0.2, 0.4}}, {"sheenRoughnessFactor", 0.6}}}}}});
    builder.json["extensionsUsed"] = {"KHR_materials_sheen"};
    builder.add_node({{"mesh", builder.add_triangle_mesh(material)}});
    const Scene scene = load(builder);
    const Material& velvet = scene.materials.at(0);
    expect_near(velvet.sheen_color, {0.9f, 0.2f, 0.4f});
    EXPECT_EQ(velvet.sheen_roughness, 0.6f);
    EXPECT_FALSE(velvet.is_lambertian()) << "a rough white diffuse with a sheen has a lobe";
    EXPECT_FALSE(test::has_warning(scene, "which xilight does not read"));

    builder.json["materials"][0]["extensions"]["KHR_materials_sheen"]["sheenRoughnessFactor"] = 1.5;
    try {
        load(builder);
        ADD_FAILURE() << "expected a SceneError";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("material 0 'velvet': KHR_materials_sheen.sheenRoughnessFactor is outside [0, 1]"),
                  std::string::npos)
            << e.what();
    }
}

// KHR_materials_ior and KHR_materials_specular: their factors are read, and
// an ior below 1 is an error naming the material (the specular textures:
// test_loader_textures.cpp).
TEST(LoaderMaterials, IorAndSpecularAreRead) {
    GltfBuilder builder;
    const int material = builder.add_material(
        {{"name", "glass"},
         {"extensions", {{"KHR_materials_ior", {{"ior", 2.0}}},
                         {"KHR_materials_specular", {{"specularFactor", 0.5}, {"specularColorFactor", {1.0, 0.5, 0.25}}}}}}});
    builder.json["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_specular"};
    builder.add_node({{"mesh", builder.add_triangle_mesh(material)}});
    const Scene scene = load(builder);
    const Material& glass = scene.materials.at(0);
    EXPECT_EQ(glass.ior, 2.0f);
    EXPECT_EQ(glass.specular, 0.5f);
    expect_near(glass.specular_color, {1.0f, 0.5f, 0.25f});
    expect_near(glass.dielectric_f0(), glm::vec3(1.0f, 0.5f, 0.25f) / 9.0f);  // ((2 - 1) / (2 + 1))^2 = 1/9
    EXPECT_FALSE(glass.is_lambertian());
    EXPECT_FALSE(test::has_warning(scene, "which xilight does not read"));
    EXPECT_EQ(Material{}.dielectric_f0(), glm::vec3(0.04f)) << "glTF's defaults give exactly 0.04";

    builder.json["materials"][0]["extensions"]["KHR_materials_ior"]["ior"] = 0.5;
    try {
        load(builder);
        ADD_FAILURE() << "expected a SceneError";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("material 0 'glass': KHR_materials_ior.ior must be a number from 1 to 10"),
                  std::string::npos) << e.what();
    }
}

// KHR_materials_unlit is read without a warning; a value that is not an
// object is an error naming the material.
TEST(LoaderMaterials, UnlitMaterialsAreMarked) {
    GltfBuilder builder;
    const int material = builder.add_material({{"name", "flat"}, {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}});
    builder.json["extensionsUsed"] = {"KHR_materials_unlit"};
    builder.add_node({{"mesh", builder.add_triangle_mesh(material)}});
    const Scene scene = load(builder);
    EXPECT_TRUE(scene.materials.at(0).unlit);
    for (const std::string& w : scene.warnings) EXPECT_EQ(w.find("KHR_materials_unlit"), std::string::npos) << w;

    builder.json["materials"][0]["extensions"]["KHR_materials_unlit"] = 1;
    try {
        load(builder);
        ADD_FAILURE() << "expected a SceneError";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("materials[0].extensions.KHR_materials_unlit is 1, expected an object"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace xilight::scene
