// load_gltf posing a file (LoadOptions::pose): animations sampled at a time
// (step, linear, slerp, cubic spline, held past their ends), morph targets
// and skins applied at rest and when posed, malformed animations refused, and
// two Khronos samples at 1 s against an evaluation of their data written here
// from the glTF specification (issue 27).
#include "gltf_builder.hpp"
#include "scene/scene.hpp"
#include "scene_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

namespace xilight::scene {
namespace {

using test::expect_near;
using test::GltfBuilder;

Scene load_at(const GltfBuilder& builder, std::optional<double> seconds, const std::string& animation = "") {
    return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf"),
                     LoadOptions{.pose = {.seconds = seconds, .animation = animation}});
}

glm::vec3 world_vertex(const Scene& scene, std::size_t v) {
    return glm::vec3(scene.to_world(scene.primitives.at(0).vertices.at(v).position));
}

// The triangle (0,0,0) (1,0,0) (0,1,0) on a node whose `path` one sampler drives.
GltfBuilder animated_triangle(const std::string& path, const std::vector<float>& times,
                              const std::vector<float>& values, const char* type, const std::string& interpolation) {
    GltfBuilder builder;
    const int node = builder.add_node({{"mesh", builder.add_triangle_mesh()}});
    const int input = builder.add_key_times(times);
    const int output = builder.add_floats(values, type);
    builder.json["animations"] = {
        {{"name", "move"},
         {"samplers", {{{"input", input}, {"output", output}, {"interpolation", interpolation}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}}}}};
    return builder;
}

GltfBuilder sliding_triangle(const std::string& interpolation) {
    return animated_triangle("translation", {0.0f, 2.0f}, {0, 0, 0, 4, 0, 0}, "VEC3", interpolation);
}

TEST(LoaderAnimation, LinearTranslationIsInterpolatedAndHeldPastItsEnds) {
    const GltfBuilder builder = sliding_triangle("LINEAR");
    expect_near(world_vertex(load_at(builder, 0.5), 0), {1, 0, 0});
    expect_near(world_vertex(load_at(builder, 1.0), 0), {2, 0, 0});
    expect_near(world_vertex(load_at(builder, 7.0), 0), {4, 0, 0});  // past the end: the last key, no loop
    const Scene posed = load_at(builder, 1.0, "move");
    ASSERT_TRUE(posed.pose);
    EXPECT_EQ(posed.pose->animation, 0);
    EXPECT_DOUBLE_EQ(posed.pose->seconds, 1.0);
}

TEST(LoaderAnimation, WithoutATimeTheSceneIsAtRestAndSaysSo) {
    const Scene rest = load_at(sliding_triangle("LINEAR"), std::nullopt);
    EXPECT_FALSE(rest.pose);
    expect_near(world_vertex(rest, 1), {1, 0, 0});
    EXPECT_TRUE(test::has_warning(rest, "animations are not played: the scene is drawn at rest (1 animation; first: "
                                        "animation 0 'move'); --time SECONDS poses it, xilight view --play plays it"))
        << test::all_warnings(rest);
    // An animation named without a time is posed at its start.
    const Scene start = load_at(sliding_triangle("LINEAR"), std::nullopt, "0");
    ASSERT_TRUE(start.pose);
    EXPECT_DOUBLE_EQ(start.pose->seconds, 0.0);
}

TEST(LoaderAnimation, StepHoldsEachKeyUntilTheNext) {
    const GltfBuilder builder = sliding_triangle("STEP");
    expect_near(world_vertex(load_at(builder, 1.99), 0), {0, 0, 0});
    expect_near(world_vertex(load_at(builder, 2.0), 0), {4, 0, 0});
}

TEST(LoaderAnimation, CubicSplineFollowsHermiteWithTangentsScaledByTheInterval) {
    // Per key: in-tangent, value, out-tangent. From 0 to 1 over 2 s, leaving
    // at 3 units a second and arriving at rest.
    const GltfBuilder builder = animated_triangle("translation", {0.0f, 2.0f},
                                                  {0, 0, 0, 0, 0, 0, 3, 0, 0,  // key 0
                                                   0, 0, 0, 1, 0, 0, 0, 0, 0}, // key 1
                                                  "VEC3", "CUBICSPLINE");
    // s = 0.5: 0.5 * 0 + 0.125 * 2 * 3 + 0.5 * 1 - 0.125 * 2 * 0.
    expect_near(world_vertex(load_at(builder, 1.0), 0), {1.25f, 0, 0});
    expect_near(world_vertex(load_at(builder, 2.0), 0), {1, 0, 0});
}

TEST(LoaderAnimation, RotationsAreSlerpedTheShortWay) {
    const float h = std::sqrt(0.5f);
    // A quarter turn about +z, its end key stored negated (the same rotation).
    const GltfBuilder builder =
        animated_triangle("rotation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, -h, -h}, "VEC4", "LINEAR");
    const float c = std::cos(glm::radians(45.0f));
    expect_near(world_vertex(load_at(builder, 0.5), 1), {c, c, 0});
    expect_near(world_vertex(load_at(builder, 1.0), 1), {0, 1, 0});
}

// The triangle with one morph target that lifts every corner by 1 along z.
GltfBuilder lifting_triangle() {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    builder.json["meshes"][mesh]["primitives"][0]["targets"] = {
        {{"POSITION", builder.add_vec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}})}}};
    builder.add_node({{"mesh", mesh}});
    return builder;
}

TEST(LoaderAnimation, MorphWeightsComeFromTheAnimationElseTheNodeElseTheMesh) {
    GltfBuilder builder = lifting_triangle();
    EXPECT_NEAR(world_vertex(load_at(builder, std::nullopt), 0).z, 0.0f, 1e-6f);  // no weights: zeros
    builder.json["meshes"][0]["weights"] = {0.25};
    EXPECT_NEAR(world_vertex(load_at(builder, std::nullopt), 0).z, 0.25f, 1e-6f);
    builder.json["nodes"][0]["weights"] = {0.5};
    EXPECT_NEAR(world_vertex(load_at(builder, std::nullopt), 0).z, 0.5f, 1e-6f);
    const int input = builder.add_key_times({0.0f, 1.0f});
    const int output = builder.add_floats({0.0f, 1.0f}, "SCALAR");
    builder.json["animations"] = {{{"samplers", {{{"input", input}, {"output", output}}}},
                                   {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}};
    EXPECT_NEAR(world_vertex(load_at(builder, 0.75), 0).z, 0.75f, 1e-6f);
    EXPECT_FALSE(test::has_warning(load_at(builder, 0.75), "morph")) << test::all_warnings(load_at(builder, 0.75));
}

// The triangle skinned by two joints: corner 0 by joint 0, corner 1 by
// joint 1, corner 2 half by each. Joint 1 stands 2 units up z; the skinned
// node's own translation must not apply. It has no inverseBindMatrices
// (identities, as glTF allows; Debian's tinygltf alone would refuse the file),
// or ones that bind joint 1 where it stands.
GltfBuilder skinned_triangle(bool bound_where_it_stands) {
    GltfBuilder builder;
    const int mesh = builder.add_triangle_mesh();
    auto& attributes = builder.json["meshes"][mesh]["primitives"][0]["attributes"];
    attributes["JOINTS_0"] = builder.add_raw_accessor({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, test::gl_unsigned_byte,
                                                      "VEC4", 3, false);
    attributes["WEIGHTS_0"] = builder.add_floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, "VEC4");
    const int joint0 = builder.add_node({{"name", "root"}});
    const int joint1 = builder.add_child_node(joint0, {{"name", "tip"}, {"translation", {0.0, 0.0, 2.0}}});
    nlohmann::json skin = {{"joints", {joint0, joint1}}};
    if (bound_where_it_stands) {
        std::vector<float> matrices(32, 0.0f);
        for (int m = 0; m < 2; ++m) {
            for (int d = 0; d < 4; ++d) matrices[std::size_t(16 * m + 5 * d)] = 1.0f;
        }
        matrices[16 + 14] = -2.0f;  // its rest pose then moves nothing
        skin["inverseBindMatrices"] = builder.add_floats(matrices, "MAT4");
    }
    builder.json["skins"] = {skin};
    builder.add_node({{"mesh", mesh}, {"skin", 0}, {"translation", {10.0, 0.0, 0.0}}});
    return builder;
}

TEST(LoaderAnimation, SkinsPlaceVerticesByTheirJointsNotByTheirNode) {
    const Scene unbound = load_at(skinned_triangle(false), std::nullopt);
    expect_near(world_vertex(unbound, 0), {0, 0, 0});
    expect_near(world_vertex(unbound, 1), {1, 0, 2});
    expect_near(world_vertex(unbound, 2), {0, 1, 1});
    EXPECT_FALSE(test::has_warning(unbound, "skin")) << test::all_warnings(unbound);

    const Scene bound = load_at(skinned_triangle(true), std::nullopt);
    expect_near(world_vertex(bound, 1), {1, 0, 0});
    expect_near(world_vertex(bound, 2), {0, 1, 0});
}

TEST(LoaderAnimation, AnAnimatedJointMovesTheVerticesItWeighs) {
    GltfBuilder builder = skinned_triangle(true);
    const int input = builder.add_key_times({0.0f, 1.0f});
    const int output = builder.add_floats({0, 0, 2, 0, 0, 4}, "VEC3");
    builder.json["animations"] = {{{"samplers", {{{"input", input}, {"output", output}}}},
                                   {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}}};
    const Scene posed = load_at(builder, 1.0);
    expect_near(world_vertex(posed, 0), {0, 0, 0});
    expect_near(world_vertex(posed, 1), {1, 0, 2});
    expect_near(world_vertex(posed, 2), {0, 1, 1});
}

TEST(LoaderAnimation, NormalsTurnWithTheJointsThatMoveThem) {
    GltfBuilder builder = skinned_triangle(true);
    const float h = std::sqrt(0.5f);
    const int input = builder.add_key_times({0.0f, 1.0f});
    const int output = builder.add_floats({0, 0, 0, 1, h, 0, 0, h}, "VEC4");  // a quarter turn about +x
    builder.json["animations"] = {{{"samplers", {{{"input", input}, {"output", output}}}},
                                   {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}}};
    const Scene posed = load_at(builder, 1.0);
    // Corner 1 hangs from joint 1 alone: (1, 0, 0) bound at z = 2 turns to (1, 2, 2), its normal +z to -y.
    expect_near(world_vertex(posed, 1), {1, 2, 2});
    expect_near(posed.primitives[0].vertices[1].normal, {0, -1, 0});
    expect_near(posed.primitives[0].vertices[0].normal, {0, 0, 1});  // joint 0 did not move
}

void expect_scene_error(const GltfBuilder& builder, double seconds, const std::string& fragment) {
    try {
        load_at(builder, seconds);
        ADD_FAILURE() << "no error; expected one mentioning: " << fragment;
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(LoaderAnimation, MalformedAnimationsAndSkinsAreRefusedByName) {
    expect_scene_error(animated_triangle("translation", {1.0f, 0.5f}, {0, 0, 0, 1, 0, 0}, "VEC3", "LINEAR"), 0.7,
                       "animation 0 'move' channel 0 (sampler 0): key 1 is not a finite time later than the one "
                       "before (key times must increase)");
    expect_scene_error(animated_triangle("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0}, "VEC3", "CUBICSPLINE"), 0.5,
                       "has 6 values for 2 keys; CUBICSPLINE needs 9 per key");
    expect_scene_error(animated_triangle("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0}, "VEC3", "SMOOTH"), 0.5,
                       "has interpolation 'SMOOTH'; glTF defines LINEAR, STEP and CUBICSPLINE");
    expect_scene_error(animated_triangle("weights", {0.0f, 1.0f}, {0, 1}, "SCALAR", "LINEAR"), 0.5,
                       "animates the morph weights of node 0, whose mesh has no morph targets");
    GltfBuilder matrix_node = sliding_triangle("LINEAR");
    matrix_node.json["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    expect_scene_error(matrix_node, 0.5, "animates the translation of node 0, which has a matrix");

    GltfBuilder far_joint = skinned_triangle(false);
    far_joint.json["accessors"][far_joint.json["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"].get<int>()]
                  ["bufferView"] = far_joint.add_buffer_view({0, 0, 0, 0, 5, 0, 0, 0, 0, 1, 0, 0});
    expect_scene_error(far_joint, 0.0, "JOINTS_0 of mesh 0 primitive 0: vertex 1 names joint 5, but its skin has 2");
}

TEST(LoaderAnimation, AnAnimationTheFileLacksIsAPoseError) {
    const GltfBuilder builder = sliding_triangle("LINEAR");
    EXPECT_THROW(load_at(builder, 1.0, "walk"), PoseError);
    try {
        load_at(builder, 1.0, "3");
    } catch (const PoseError& e) {
        EXPECT_STREQ(e.what(), "no animation '3' to pose (the file has 1: animation 0 'move')");
    }
    // A time alone, for a file without animations, draws it as stored.
    const Scene still = load_at(test::triangle_scene(), 1.0);
    EXPECT_FALSE(still.pose);
    EXPECT_TRUE(test::has_warning(still, "the file has no animations: it is drawn as stored")) << test::all_warnings(still);
    EXPECT_THROW(load_at(test::triangle_scene(), 1.0, "walk"), PoseError);
}

// ---- Two Khronos samples, evaluated here from their JSON and buffers ----

const std::filesystem::path samples = "/usr/share/assimp/models/glTF2";

// A glTF file's JSON and buffers (data URIs or files beside it), read with no xilight code.
struct RawGltf {
    nlohmann::json json;
    std::vector<std::vector<unsigned char>> buffers;

    explicit RawGltf(const std::filesystem::path& file) {
        std::ifstream in(file);
        json = nlohmann::json::parse(in);
        for (const auto& buffer : json["buffers"]) {
            const std::string uri = buffer["uri"];
            if (uri.rfind("data:", 0) == 0) {
                buffers.push_back(xilight::test::base64_decode(uri.substr(uri.find(',') + 1)));
            } else {
                std::ifstream bin(file.parent_path() / uri, std::ios::binary);
                buffers.emplace_back(std::istreambuf_iterator<char>(bin), std::istreambuf_iterator<char>());
            }
        }
    }

    // Accessor `index`'s components as doubles (float, unsigned short).
    std::vector<double> values(int index) const {
        const auto& accessor = json["accessors"][index];
        const auto& view = json["bufferViews"][accessor["bufferView"].get<int>()];
        const std::map<std::string, int> widths{{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}};
        const int width = widths.at(accessor["type"]);
        const bool is_float = accessor["componentType"] == 5126;
        const std::size_t component = is_float ? 4 : 2;
        const std::size_t stride = view.value("byteStride", width * component);
        const unsigned char* first = buffers.at(view["buffer"].get<int>()).data() + view.value("byteOffset", 0) +
                                     accessor.value("byteOffset", 0);
        std::vector<double> out;
        for (std::size_t i = 0; i < accessor["count"].get<std::size_t>(); ++i) {
            for (int c = 0; c < width; ++c) {
                const unsigned char* at = first + i * stride + std::size_t(c) * component;
                if (is_float) {
                    float f;
                    std::memcpy(&f, at, 4);
                    out.push_back(f);
                } else {
                    std::uint16_t u;
                    std::memcpy(&u, at, 2);
                    out.push_back(u);
                }
            }
        }
        return out;
    }

    // Sampler `s` of animation 0, linear, at `seconds` (inside its keys).
    std::vector<double> linear_sample(int s, double seconds) const {
        const auto& sampler = json["animations"][0]["samplers"][s];
        const std::vector<double> times = values(sampler["input"]), out = values(sampler["output"]);
        const std::size_t width = out.size() / times.size();
        std::size_t k = 0;
        while (times[k + 1] <= seconds) ++k;
        const double f = (seconds - times[k]) / (times[k + 1] - times[k]);
        std::vector<double> v(width);
        for (std::size_t c = 0; c < width; ++c) v[c] = out[k * width + c] + f * (out[(k + 1) * width + c] - out[k * width + c]);
        return v;
    }
};

glm::dvec3 point(const std::vector<double>& values, std::size_t i) { return {values[3 * i], values[3 * i + 1], values[3 * i + 2]}; }

TEST(LoaderAnimation, AnimatedMorphCubeAtOneSecondIsItsTargetsBlendedByTheSampledWeights) {
    const std::filesystem::path file = samples / "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";
    ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing (scripts/install-deps.sh installs assimp-testmodels)";
    const RawGltf raw(file);
    const std::vector<double> weights = raw.linear_sample(0, 1.0);
    ASSERT_EQ(weights.size(), 2u);
    const auto& primitive = raw.json["meshes"][0]["primitives"][0];
    const std::vector<double> base = raw.values(primitive["attributes"]["POSITION"]);
    const std::vector<double> target0 = raw.values(primitive["targets"][0]["POSITION"]);
    const std::vector<double> target1 = raw.values(primitive["targets"][1]["POSITION"]);
    const auto& node = raw.json["nodes"][0];
    const glm::dquat rotation(node["rotation"][3], node["rotation"][0], node["rotation"][1], node["rotation"][2]);
    const glm::dmat4 world = glm::scale(glm::dmat4(glm::mat4_cast(rotation)),
                                        glm::dvec3(node["scale"][0], node["scale"][1], node["scale"][2]));

    const Scene posed = load_gltf(file, {.pose = {.seconds = 1.0}});
    const Scene rest = load_gltf(file);
    ASSERT_EQ(posed.primitives.at(0).vertices.size(), base.size() / 3);
    double moved = 0.0;
    for (std::size_t v = 0; v < base.size() / 3; ++v) {
        const glm::dvec3 local = point(base, v) + weights[0] * point(target0, v) + weights[1] * point(target1, v);
        const glm::dvec3 expected = glm::dvec3(world * glm::dvec4(local, 1.0));
        expect_near(world_vertex(posed, v), glm::vec3(expected), 1e-4f);
        moved = std::max(moved, double(glm::length(world_vertex(posed, v) - world_vertex(rest, v))));
    }
    EXPECT_GT(moved, 0.5);  // of a 2-unit cube: the pose is not the rest shape
}

TEST(LoaderAnimation, SimpleSkinAtOneSecondIsItsVerticesBlendedByTheSampledJoints) {
    const std::filesystem::path file = samples / "simple_skin/simple_skin.gltf";
    ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing (scripts/install-deps.sh installs assimp-testmodels)";
    const RawGltf raw(file);
    // Node 0 holds the skinned mesh and, as children, joint 1 (translated) and
    // its child joint 2, whose rotation animation 0 drives.
    const auto& nodes = raw.json["nodes"];
    ASSERT_EQ(raw.json["skins"][0]["joints"], nlohmann::json({1, 2}));
    ASSERT_EQ(raw.json["animations"][0]["channels"][0]["target"]["node"], 2);
    const glm::dmat4 joint1 = glm::translate(glm::dmat4(1.0), glm::dvec3(nodes[1]["translation"][0],
                                                                         nodes[1]["translation"][1],
                                                                         nodes[1]["translation"][2]));
    const std::vector<double> q = raw.linear_sample(0, 1.0);
    const glm::dmat4 joint2 = joint1 * glm::mat4_cast(glm::normalize(glm::dquat(q[3], q[0], q[1], q[2])));
    const std::vector<double> binds = raw.values(raw.json["skins"][0]["inverseBindMatrices"]);
    const glm::dmat4 joint_matrix[2] = {joint1 * glm::dmat4(glm::make_mat4(binds.data())),
                                        joint2 * glm::dmat4(glm::make_mat4(binds.data() + 16))};
    const auto& attributes = raw.json["meshes"][0]["primitives"][0]["attributes"];
    const std::vector<double> positions = raw.values(attributes["POSITION"]);
    const std::vector<double> joints = raw.values(attributes["JOINTS_0"]), weights = raw.values(attributes["WEIGHTS_0"]);
    const std::vector<double> indices = raw.values(raw.json["meshes"][0]["primitives"][0]["indices"]);

    const Scene posed = load_gltf(file, {.pose = {.seconds = 1.0}});
    const Scene rest = load_gltf(file);
    // No normals in the file: every triangle gets its own three vertices, in order.
    const auto& vertices = posed.primitives.at(0).vertices;
    ASSERT_EQ(vertices.size(), indices.size());
    double moved = 0.0;
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const auto v = std::size_t(indices[i]);
        glm::dmat4 blend(0.0);
        for (std::size_t k = 0; k < 4; ++k) blend += weights[4 * v + k] * joint_matrix[std::size_t(joints[4 * v + k])];
        const glm::dvec3 expected = glm::dvec3(blend * glm::dvec4(point(positions, v), 1.0));
        expect_near(glm::vec3(posed.to_world(vertices[i].position)), glm::vec3(expected), 1e-5f);
        moved = std::max(moved, double(glm::length(posed.to_world(vertices[i].position) -
                                                   rest.to_world(rest.primitives[0].vertices[i].position))));
    }
    EXPECT_GT(moved, 0.1);  // of a 2-unit strip
}

}  // namespace
}  // namespace xilight::scene
