// Render space (scene/render_space.hpp): a scene far from its file's origin
// is moved near zero in double precision, its camera and lights with it, and
// a file whose float32 vertices already lost the precision gets a warning
// that says how much.
#include "gltf_builder.hpp"
#include "scene/render_space.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace xilight::scene {
namespace {

using test::GltfBuilder;

Scene load(const GltfBuilder& builder) { return load_gltf(builder.write_gltf(test::fresh_test_directory() / "scene.gltf")); }

constexpr const char* precision_warning = "holds its positions to";

TEST(RenderOrigin, ASceneNearItsOriginKeepsIt) {
    EXPECT_EQ(render_origin({0, 0, 0}, {1, 1, 1}), glm::dvec3(0.0));
    EXPECT_EQ(render_origin({15, 0, 0}, {16, 1, 1}), glm::dvec3(0.0));  // 15.5 units off, 1.7 across
    EXPECT_NE(render_origin({40, 0, 0}, {41, 1, 1}), glm::dvec3(0.0));
    // The Cornell box: its centre (278, 274, -280) is within a third of its 956-unit diagonal.
    EXPECT_EQ(render_origin({0, 0, -560}, {556, 548, 0}), glm::dvec3(0.0));
}

TEST(RenderOrigin, AFarSceneLandsWithinHalfAPowerOfTwoOfItsDiagonal) {
    const glm::dvec3 min(1e9, -2e7, 5e8 + 0.25), max = min + glm::dvec3(3.0, 1.0, 2.0);
    const glm::dvec3 origin = render_origin(min, max);
    const double q = 4.0;  // the power of two at or above the diagonal, sqrt(14)
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_EQ(std::fmod(origin[axis], q), 0.0) << axis;
        EXPECT_LE(std::abs(0.5 * (min[axis] + max[axis]) - origin[axis]), q / 2) << axis;
    }
}

TEST(RenderOrigin, AnEmptyOrNonFiniteBoxKeepsZero) {
    EXPECT_EQ(render_origin({5, 5, 5}, {5, 5, 5}), glm::dvec3(0.0));
    EXPECT_EQ(render_origin({0, 0, 0}, {INFINITY, 0, 0}), glm::dvec3(0.0));
}

TEST(FloatStep, IsTheSpacingOfFloatsAndDoubles) {
    EXPECT_EQ(float_step(1.0), std::ldexp(1.0, -23));
    EXPECT_EQ(float_step(1.5), std::ldexp(1.0, -23));
    EXPECT_EQ(float_step(1e6), 0.0625);  // 2^19 <= 1e6 < 2^20
    EXPECT_EQ(float_step(-1e6), 0.0625);
    EXPECT_EQ(double_step(1.0), std::ldexp(1.0, -52));
    EXPECT_GT(float_step(0.0), 0.0);
}

// A unit triangle whose node is `offset` away, with a camera and a point light
// beside it: in render space they keep their relative placement to full float
// precision, however far the offset.
GltfBuilder far_triangle(glm::dvec3 offset) {
    GltfBuilder builder;
    const int parent = builder.add_node({{"translation", {offset.x, offset.y, offset.z}}});
    builder.add_child_node(parent, {{"mesh", builder.add_triangle_mesh()}});
    builder.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}, {"zfar", 100.0}}}}};
    builder.add_child_node(parent, {{"camera", 0}, {"translation", {0.25, 0.25, 3.0}}});
    builder.json["extensionsUsed"] = {"KHR_lights_punctual"};
    builder.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 1.0}}};
    builder.add_child_node(parent, {{"translation", {0.5, 0.5, 1.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    return builder;
}

TEST(RenderSpace, OffsetsInTheNodesKeepFullPrecision) {
    const Scene near = load(far_triangle(glm::dvec3(0.0)));
    EXPECT_EQ(near.origin, glm::dvec3(0.0));
    for (const double distance : {1e3, 1e7, 1e12}) {
        const glm::dvec3 offset(distance, -0.5 * distance, distance);
        const Scene far = load(far_triangle(offset));
        EXPECT_FALSE(test::has_warning(far, precision_warning)) << test::all_warnings(far);
        EXPECT_NE(far.origin, glm::dvec3(0.0));
        // Every point relative to the triangle's first corner as at the origin.
        const glm::dvec3 corner = far.to_world(far.primitives[0].vertices[0].position);
        auto relative = [&](glm::vec3 p) { return glm::vec3(far.to_world(p) - corner); };
        EXPECT_EQ(glm::vec3(corner - offset), near.primitives[0].vertices[0].position) << distance;
        for (std::size_t v = 0; v < 3; ++v) {
            EXPECT_EQ(relative(far.primitives[0].vertices[v].position), near.primitives[0].vertices[v].position) << distance;
        }
        EXPECT_EQ(relative(far.camera.position), near.camera.position) << distance;
        EXPECT_EQ(relative(far.lights[0].position), near.lights[0].position) << distance;
        EXPECT_EQ(relative(far.bounds.max), near.bounds.max) << distance;
        // Render space holds the scene near zero.
        EXPECT_LT(glm::length(far.bounds.center()), 2.0f) << distance;
    }
}

TEST(RenderSpace, CommandLinePointsGoBothWaysExactly) {
    // Within 2^29 times the point's size of the origin: 3e5 and 0.1.
    const Scene far = load(far_triangle(glm::dvec3(3e5, 0.0, -2e5)));
    ASSERT_NE(far.origin, glm::dvec3(0.0));
    const glm::vec3 render_point(0.1f, -0.2f, 0.3f);
    EXPECT_EQ(far.to_render(far.to_world(render_point)), render_point);
}

// The same triangle with the offset in its float32 vertices: the file holds
// them to float32's spacing there, which the warning names.
GltfBuilder baked_triangle(float offset) {
    GltfBuilder builder;
    const int positions = builder.add_vec3({{offset, offset, offset}, {offset + 1.0f, offset, offset}, {offset, offset + 1.0f, offset}});
    builder.add_node({{"mesh", builder.add_mesh(positions)}});
    return builder;
}

TEST(RenderSpace, OffsetsBakedIntoTheVerticesWarnWithTheLostPrecision) {
    EXPECT_FALSE(test::has_warning(load(baked_triangle(1000.0f)), precision_warning));
    const Scene far = load(baked_triangle(1e6f));  // float32 spacing 0.0625 against a 1.4-unit triangle
    ASSERT_TRUE(test::has_warning(far, precision_warning)) << test::all_warnings(far);
    EXPECT_TRUE(test::has_warning(far, "holds its positions to 0.0625 units, 4.4% of the scene's size (1.41)"))
        << test::all_warnings(far);
    EXPECT_TRUE(test::has_warning(far, "its float32 vertices lie 1e+06 units from their node's origin"))
        << test::all_warnings(far);
    EXPECT_TRUE(test::has_warning(far, "put the offset in its translation")) << test::all_warnings(far);
}

TEST(RenderSpace, NodesBeyondWhatDoublesHoldWarnToo) {
    const Scene far = load(far_triangle(glm::dvec3(1e17, 0.0, 0.0)));  // double spacing 16 against 1.4 units
    EXPECT_TRUE(test::has_warning(far, "its node lies 1e+17 units from the file's origin")) << test::all_warnings(far);
}

}  // namespace
}  // namespace xilight::scene
