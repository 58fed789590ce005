// load_gltf: punctual and area lights, cameras, and the defaults for files
// without them.
#include "gltf_builder.hpp"
#include "scene/camera.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace xilight::scene {
namespace {

using test::expect_near;
using test::GltfBuilder;

Scene load(const GltfBuilder& builder) { return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf")); }

nlohmann::json rotation_about(glm::vec3 axis, float degrees) {
    const float half = glm::radians(degrees) / 2.0f;
    return {axis.x * std::sin(half), axis.y * std::sin(half), axis.z * std::sin(half), std::cos(half)};
}

nlohmann::json light_on_node(int light) { return {{"KHR_lights_punctual", {{"light", light}}}}; }

// Three punctual lights on nodes pointing down (-90 degrees about X turns -Z into -Y).
GltfBuilder builder_with_punctual_lights() {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["extensionsUsed"] = {"KHR_lights_punctual"};
    builder.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"name", "bulb"}, {"type", "point"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 8.0}},
        {{"name", "torch"}, {"type", "spot"}, {"intensity", 2.0}, {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}},
        {{"name", "sun"}, {"type", "directional"}, {"color", {0.0, 0.0, 1.0}}, {"intensity", 3.0}}};
    for (int light = 0; light < 3; ++light) {
        builder.add_node({{"translation", {1.0, 2.0 + light, 3.0}},
                          {"rotation", rotation_about({1, 0, 0}, -90)},
                          {"extensions", light_on_node(light)}});
    }
    return builder;
}

TEST(LoaderLights, PunctualLightsOfEachTypeAreReadFromTheirNodes) {
    const Scene scene = load(builder_with_punctual_lights());
    ASSERT_EQ(scene.lights.size(), 3u);
    const Light& bulb = scene.lights[0];
    EXPECT_EQ(bulb.name, "bulb");
    EXPECT_EQ(bulb.type, LightType::point);
    expect_near(bulb.position, {1, 2, 3});
    expect_near(bulb.color, {8.0f, 4.0f, 2.0f});

    const Light& torch = scene.lights[1];
    EXPECT_EQ(torch.type, LightType::spot);
    expect_near(torch.position, {1, 3, 3});
    expect_near(torch.direction, {0, -1, 0});
    expect_near(torch.color, glm::vec3(2.0f));  // color defaults to white
    EXPECT_FLOAT_EQ(torch.inner_cone, 0.1f);
    EXPECT_FLOAT_EQ(torch.outer_cone, 0.5f);

    const Light& sun = scene.lights[2];
    EXPECT_EQ(sun.type, LightType::directional);
    expect_near(sun.direction, {0, -1, 0});
    expect_near(sun.color, {0.0f, 0.0f, 3.0f});
    for (const Light& light : scene.lights) EXPECT_FALSE(light.is_default);
    EXPECT_FALSE(test::has_warning(scene, "no light"));
}

// KHR_lights_punctual has no size; extras.radius makes a point or spot light a ball.
TEST(LoaderLights, ExtrasRadiusMakesAPointOrSpotLightABall) {
    GltfBuilder builder = builder_with_punctual_lights();
    auto& lights = builder.json["extensions"]["KHR_lights_punctual"]["lights"];
    lights[0]["extras"] = {{"radius", 0.25}};
    lights[1]["extras"] = {{"radius", 0.5}, {"other", "kept"}};
    lights[2]["extras"] = {{"radius", 1.0}};
    const Scene scene = load(builder);
    EXPECT_FLOAT_EQ(scene.lights[0].radius, 0.25f);
    EXPECT_FLOAT_EQ(scene.lights[1].radius, 0.5f);
    EXPECT_FLOAT_EQ(scene.lights[2].radius, 0.0f);
    EXPECT_TRUE(test::has_warning(scene, "light 2 'sun': extras.radius is ignored on a directional light"));
    EXPECT_FLOAT_EQ(load(builder_with_punctual_lights()).lights[0].radius, 0.0f) << "no radius: a point";
}

TEST(LoaderLights, ARadiusThatIsNotANumberFromZeroIsAnErrorNamingTheLight) {
    for (const nlohmann::json& radius : {nlohmann::json(-1.0), nlohmann::json("wide"), nlohmann::json(1e30)}) {
        SCOPED_TRACE(radius.dump());
        GltfBuilder builder = builder_with_punctual_lights();
        builder.json["extensions"]["KHR_lights_punctual"]["lights"][0]["extras"] = {{"radius", radius}};
        test::expect_scene_error(builder.write_gltf(test::fresh_test_directory() / "scene.gltf"),
                                 {"scene.gltf", "light 0 'bulb': extras.radius must be a number from 0 to 1e18"});
    }
}

TEST(LoaderLights, EmissivePrimitivesBecomeAreaLightsAheadOfPunctualOnes) {
    GltfBuilder builder = builder_with_punctual_lights();
    const int glow = builder.add_material({{"emissiveFactor", {1.0, 1.0, 0.5}},
                                           {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 10.0}}}}}});
    // A unit square at height 4, counter-clockwise seen from below: it faces down.
    const int positions = builder.add_vec3({{1, 4, 0}, {1, 4, 1}, {0, 4, 1}, {0, 4, 0}});
    const int indices = builder.add_indices({0, 1, 2, 0, 2, 3}, test::gl_unsigned_byte);
    builder.add_node({{"mesh", builder.add_mesh(positions, -1, indices, glow)}});
    const Scene scene = load(builder);

    ASSERT_EQ(scene.lights.size(), 4u);
    const Light& panel = scene.lights[0];
    EXPECT_EQ(panel.type, LightType::area);
    expect_near(panel.color, {10.0f, 10.0f, 5.0f});
    expect_near(panel.direction, {0, -1, 0});
    expect_near(panel.position, {0.5f, 4.0f, 0.5f});
    ASSERT_EQ(panel.triangles.size(), 6u);
    for (std::size_t t = 0; t < 2; ++t) {
        const glm::vec3 a = panel.triangles[3 * t], b = panel.triangles[3 * t + 1], c = panel.triangles[3 * t + 2];
        expect_near(glm::normalize(glm::cross(b - a, c - a)), {0, -1, 0});
    }
    EXPECT_EQ(scene.lights[1].name, "bulb");
    EXPECT_EQ(scene.primitives.size(), 2u);  // the emitter stays visible geometry
}

TEST(LoaderLights, NoLightGivesADefaultSunAndSkyWithAWarning) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{0, 0, 0}, {4, 0, 0}, {0, 2, 6}});
    builder.add_node({{"mesh", builder.add_mesh(positions)}});
    const Scene scene = load(builder);
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& light = scene.lights[0];
    EXPECT_TRUE(light.is_default);
    EXPECT_EQ(light.type, LightType::directional);
    expect_near(light.color, glm::vec3(2.0f));
    // From above and in front of the camera: it travels down and away from it.
    EXPECT_NEAR(glm::dot(light.direction, glm::vec3(0, 1, 0)), -std::sin(glm::radians(50.0f)), 1e-5f);
    EXPECT_GT(glm::dot(light.direction, scene.camera.forward), 0.5f);
    expect_near(scene.default_sky, glm::vec3(0.25f));
    EXPECT_TRUE(test::has_warning(scene, "no light; using a default sun")) << test::all_warnings(scene);
}

TEST(LoaderLights, SceneWithLightsHasNoDefaultSky) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh(builder.add_material({{"emissiveFactor", {1, 1, 1}}}))}});
    EXPECT_EQ(load(builder).default_sky, glm::vec3(0.0f));
}

TEST(LoaderCameras, FirstPerspectiveCameraIsPlacedByItsNode) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["cameras"] = {
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 50.0}, {"aspectRatio", 1.5}}}},
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.3}, {"znear", 1.0}}}}};
    const int parent = builder.add_node({{"translation", {0, 1, 0}}});
    // A quarter turn about +Y: the camera's -Z becomes -X.
    builder.add_child_node(parent, {{"camera", 0}, {"translation", {0, 0, 5}}, {"rotation", rotation_about({0, 1, 0}, 90)}});
    builder.add_node({{"camera", 1}});
    const Scene scene = load(builder);
    const Camera& camera = scene.camera;
    EXPECT_FALSE(camera.is_default);
    expect_near(camera.position, {0, 1, 5});
    expect_near(camera.forward, {-1, 0, 0});
    expect_near(camera.up, {0, 1, 0});
    EXPECT_FLOAT_EQ(camera.yfov, 0.8f);
    EXPECT_FLOAT_EQ(camera.znear, 0.1f);
    EXPECT_FLOAT_EQ(camera.zfar, 50.0f);
    EXPECT_FALSE(test::has_warning(scene, "no camera"));
    // Every perspective camera is kept, in node order, for --camera; the second has no zfar.
    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_EQ(scene.cameras[0].position, camera.position);
    EXPECT_FLOAT_EQ(scene.cameras[1].yfov, 0.3f);
    EXPECT_GT(scene.cameras[1].zfar, scene.cameras[1].znear);
}

TEST(LoaderCameras, ACameraIsNamedByItselfElseByItsNode) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["cameras"] = {{{"name", "lens"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}},
                               {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
    builder.add_node({{"camera", 0}, {"translation", {0, 0, 5}}});
    builder.add_node({{"name", "tripod"}, {"camera", 1}, {"translation", {0, 0, 6}}});
    const Scene scene = load(builder);
    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_EQ(scene.cameras[0].name, "lens");
    EXPECT_EQ(scene.cameras[1].name, "tripod");
}

TEST(LoaderCameras, MissingZfarIsDerivedFromTheBounds) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.01}}}}};
    builder.add_node({{"camera", 0}, {"translation", {0, 0, 10}}});
    const Scene scene = load(builder);
    // The farthest corner of the bounds, (1, 1, 0), is sqrt(102) away.
    EXPECT_GT(scene.camera.zfar, std::sqrt(102.0f));
    EXPECT_TRUE(std::isfinite(scene.camera.zfar));
    EXPECT_TRUE(test::has_warning(scene, "no zfar")) << test::all_warnings(scene);
}

TEST(LoaderCameras, OrthographicCamerasKeepTheirHeightAndPlanes) {
    GltfBuilder builder;
    builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    builder.json["cameras"] = {{{"name", "top"},
                                {"type", "orthographic"},
                                {"orthographic", {{"xmag", 3.0}, {"ymag", -1.5}, {"znear", 0.0}, {"zfar", 10.0}}}}};
    builder.add_node({{"camera", 0}, {"translation", {0, 0, 5}}});
    const Scene scene = load(builder);
    EXPECT_FALSE(scene.camera.is_default);
    EXPECT_TRUE(scene.camera.orthographic());
    EXPECT_FLOAT_EQ(scene.camera.ymag, 1.5f);  // its size; glTF's sign says nothing the image needs
    EXPECT_FLOAT_EQ(scene.camera.znear, 0.0f);
    EXPECT_FLOAT_EQ(scene.camera.zfar, 10.0f);
    EXPECT_EQ(scene.camera.name, "top");
    EXPECT_FALSE(test::has_warning(scene, "orthographic")) << test::all_warnings(scene);

    builder.json["cameras"][0]["orthographic"]["znear"] = 20.0;
    test::expect_scene_error(builder.write_gltf(test::fresh_test_directory() / "flat.gltf"),
                             {"camera 0 'top': zfar must be greater than znear"});
    builder.json["cameras"][0]["orthographic"]["znear"] = 0.0;
    builder.json["cameras"][0]["orthographic"]["ymag"] = 0.0;
    test::expect_scene_error(builder.write_gltf(test::fresh_test_directory() / "zero.gltf"),
                             {"camera 0 'top': ymag must be a non-zero number"});
}

TEST(LoaderCameras, NoCameraGivesAThreeQuarterViewFramingTheBoundsWithAWarning) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{-3, 0, -1}, {5, 0, -1}, {0, 4, 2}});
    builder.add_node({{"mesh", builder.add_mesh(positions)}});
    const Scene scene = load(builder);
    const Camera& camera = scene.camera;
    EXPECT_TRUE(camera.is_default);
    // From above and to the side, as glTF viewers start: 30 degrees up, 45 degrees around from +Z to +X.
    const glm::vec3 side = glm::normalize(camera.position - scene.bounds.center());
    EXPECT_NEAR(glm::degrees(std::asin(side.y)), 30.0f, 1e-3f);
    EXPECT_NEAR(glm::degrees(std::atan2(side.x, side.z)), 45.0f, 1e-3f);
    expect_near(camera.forward, -side);
    EXPECT_NEAR(glm::dot(camera.up, camera.forward), 0.0f, 1e-6f);
    EXPECT_GT(camera.up.y, 0.0f);
    EXPECT_NEAR(glm::degrees(camera.yfov), 45.0f, 1e-4f);
    EXPECT_TRUE(test::has_warning(scene, "no camera; using a default camera framing the scene"))
        << test::all_warnings(scene);

    const glm::mat4 clip_from_world = projection_matrix(camera, 1.0f) * view_matrix(camera);
    for (int c = 0; c < 8; ++c) {
        const Bounds& b = scene.bounds;
        const glm::vec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
        const glm::vec4 clip = clip_from_world * glm::vec4(corner, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        EXPECT_LE(std::abs(ndc.x), 1.0f) << c;
        EXPECT_LE(std::abs(ndc.y), 1.0f) << c;
        EXPECT_GT(ndc.z, 0.0f) << c;
        EXPECT_LT(ndc.z, 1.0f) << c;
    }
}

}  // namespace
}  // namespace xilight::scene
