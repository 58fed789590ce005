// View/projection conventions, and the Cornell box camera of the thesis's
// Table 4.1 checked against the analytic pinhole projection.
#include "scene/camera.hpp"
#include "scene/scene_defaults.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace xilight::scene {
namespace {

Camera camera_at_origin_looking_down_minus_z() {
    Camera camera;
    camera.position = glm::vec3(0.0f);
    camera.forward = glm::vec3(0.0f, 0.0f, -1.0f);
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.yfov = glm::radians(60.0f);
    camera.znear = 0.5f;
    camera.zfar = 100.0f;
    return camera;
}

TEST(CameraProjection, ViewAxisLandsOnImageCentre) {
    const glm::vec2 pixel = project_to_pixel(camera_at_origin_looking_down_minus_z(), {640, 480}, {0.0f, 0.0f, -7.0f});
    EXPECT_NEAR(pixel.x, 320.0f, 1e-3f);
    EXPECT_NEAR(pixel.y, 240.0f, 1e-3f);
}

TEST(CameraProjection, UpIsTheTopRowAndRightIsTheRightColumn) {
    const Camera camera = camera_at_origin_looking_down_minus_z();
    const glm::vec2 above = project_to_pixel(camera, {640, 480}, {0.0f, 1.0f, -5.0f});
    const glm::vec2 right = project_to_pixel(camera, {640, 480}, {1.0f, 0.0f, -5.0f});
    EXPECT_LT(above.y, 240.0f);
    EXPECT_NEAR(above.x, 320.0f, 1e-3f);
    EXPECT_GT(right.x, 320.0f);
    EXPECT_NEAR(right.y, 240.0f, 1e-3f);
}

TEST(CameraProjection, TopOfTheFieldOfViewIsRowZero) {
    const Camera camera = camera_at_origin_looking_down_minus_z();
    const float depth = 5.0f;
    const glm::vec2 top = project_to_pixel(camera, {640, 480}, {0.0f, depth * std::tan(0.5f * camera.yfov), -depth});
    EXPECT_NEAR(top.y, 0.0f, 1e-3f);
}

TEST(CameraProjection, DepthIsZeroAtNearAndOneAtFar) {
    const Camera camera = camera_at_origin_looking_down_minus_z();
    const glm::mat4 clip_from_world = projection_matrix(camera, 1.0f) * view_matrix(camera);
    const glm::vec4 near_point = clip_from_world * glm::vec4(0.0f, 0.0f, -camera.znear, 1.0f);
    const glm::vec4 far_point = clip_from_world * glm::vec4(0.0f, 0.0f, -camera.zfar, 1.0f);
    EXPECT_NEAR(near_point.z / near_point.w, 0.0f, 1e-6f);
    EXPECT_NEAR(far_point.z / far_point.w, 1.0f, 1e-6f);
}

TEST(CameraProjection, AnOrthographicCameraMapsYmagToTheImageEdgesAtEveryDepth) {
    Camera camera = camera_at_origin_looking_down_minus_z();
    camera.ymag = 2.0f;
    camera.znear = 0.0f;
    for (float depth : {0.5f, 5.0f, 80.0f}) {
        const glm::vec2 top = project_to_pixel(camera, {640, 480}, {0.0f, 2.0f, -depth});
        const glm::vec2 right = project_to_pixel(camera, {640, 480}, {2.0f * 640.0f / 480.0f, 0.0f, -depth});
        EXPECT_NEAR(top.y, 0.0f, 1e-3f) << depth;
        EXPECT_NEAR(top.x, 320.0f, 1e-3f) << depth;
        EXPECT_NEAR(right.x, 640.0f, 1e-3f) << depth;
    }
    const glm::mat4 clip_from_world = projection_matrix(camera, 1.0f) * view_matrix(camera);
    EXPECT_NEAR((clip_from_world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)).z, 0.0f, 1e-6f);
    EXPECT_NEAR((clip_from_world * glm::vec4(0.0f, 0.0f, -camera.zfar, 1.0f)).z, 1.0f, 1e-6f);
}

TEST(Framing, AnOrthographicFramingHoldsEveryCornerWithTheMargin) {
    const Bounds bounds{{-1.0f, -0.5f, -2.0f}, {3.0f, 1.5f, 0.0f}};
    for (float aspect : {0.5f, 1.0f, 2.0f}) {
        const Camera camera = framing_orthographic_camera(bounds, {1.0f, -1.0f, -1.0f}, {0.0f, 1.0f, 0.0f}, aspect);
        ASSERT_TRUE(camera.orthographic());
        const glm::uvec2 size(unsigned(400 * aspect), 400u);
        float nearest_edge = 1.0f;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? bounds.max.x : bounds.min.x, (c & 2) ? bounds.max.y : bounds.min.y,
                                   (c & 4) ? bounds.max.z : bounds.min.z);
            const glm::vec2 p = project_to_pixel(camera, size, corner) / glm::vec2(size);
            nearest_edge = std::min({nearest_edge, p.x, p.y, 1.0f - p.x, 1.0f - p.y});
            const float depth = glm::dot(corner - camera.position, camera.forward);
            EXPECT_GT(depth, camera.znear);
            EXPECT_LT(depth, camera.zfar);
        }
        // The tightest side keeps 5% of the image free, and no more.
        EXPECT_NEAR(nearest_edge, 0.5f * framing_margin, 1e-4f) << aspect;
    }
}

TEST(CameraProjection, ViewMatrixMovesTheCameraToTheOrigin) {
    Camera camera = camera_at_origin_looking_down_minus_z();
    camera.position = glm::vec3(3.0f, -2.0f, 8.0f);
    const glm::vec4 eye = view_matrix(camera) * glm::vec4(camera.position, 1.0f);
    EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-5f);
}

// Table 4.1: pinhole at (278, 273, -800) looking along +z, focal length
// 0.035 m, film 0.025 m over 800 pixels. Looking along +z with +y up, +x is to
// the left of the image, so x_pixel falls as world x grows.
glm::dvec2 table_4_1_pixel(glm::dvec3 world) {
    const double focal_in_pixels = 0.035 / 0.025 * 800.0;
    const double depth = world.z - (-800.0);
    return {400.0 - (world.x - 278.0) / depth * focal_in_pixels, 400.0 - (world.y - 273.0) / depth * focal_in_pixels};
}

class CornellBoxCamera : public ::testing::Test {
protected:
    static void SetUpTestSuite() { scene_ = new Scene(load_gltf(test::source_dir() / "scenes/cornell_box.gltf")); }
    static void TearDownTestSuite() {
        delete scene_;
        scene_ = nullptr;
    }
    static const Scene& scene() { return *scene_; }

private:
    static inline Scene* scene_ = nullptr;
};

TEST_F(CornellBoxCamera, BackWallCornersProjectToTheAnalyticPixels) {
    const glm::dvec3 corners[] = {{549.6, 0, 559.2}, {0, 0, 559.2}, {0, 548.8, 559.2}, {556, 548.8, 559.2}};
    for (const glm::dvec3& corner : corners) {
        const glm::vec2 pixel = project_to_pixel(scene().camera, {800, 800}, glm::vec3(corner));
        const glm::dvec2 expected = table_4_1_pixel(corner);
        EXPECT_NEAR(pixel.x, expected.x, 0.01) << corner.x << " " << corner.y << " " << corner.z;
        EXPECT_NEAR(pixel.y, expected.y, 0.01) << corner.x << " " << corner.y << " " << corner.z;
    }
}

TEST_F(CornellBoxCamera, MatchesTable41) {
    const Camera& camera = scene().camera;
    EXPECT_FALSE(camera.is_default);
    EXPECT_EQ(camera.position, glm::vec3(278.0f, 273.0f, -800.0f));
    EXPECT_NEAR(glm::distance(camera.forward, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(camera.up, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(camera.yfov, 2.0 * std::atan(0.0125 / 0.035), 1e-7);
    EXPECT_NEAR(glm::degrees(camera.yfov), 39.31f, 0.01f);
    EXPECT_EQ(camera.znear, 10.0f);
    EXPECT_EQ(camera.zfar, 3000.0f);
}

std::uint32_t material_named(const Scene& scene, const std::string& name) {
    for (std::uint32_t m = 0; m < scene.materials.size(); ++m) {
        if (scene.materials[m].name == name) return m;
    }
    ADD_FAILURE() << "no material " << name;
    return 0;
}

// Every vertex of the walls of `material` lands on one side of the image's centre column.
void expect_walls_project_to(const Scene& scene, const std::string& material, bool left_half) {
    const std::uint32_t wanted = material_named(scene, material);
    int vertices = 0;
    for (const Primitive& primitive : scene.primitives) {
        if (primitive.material != wanted) continue;
        for (const Vertex& vertex : primitive.vertices) {
            const float x = project_to_pixel(scene.camera, {800, 800}, vertex.position).x;
            if (left_half) {
                EXPECT_LT(x, 400.0f) << material;
            } else {
                EXPECT_GT(x, 400.0f) << material;
            }
            ++vertices;
        }
    }
    EXPECT_GT(vertices, 0) << material;
}

TEST_F(CornellBoxCamera, RedWallIsOnTheLeftAndGreenWallOnTheRight) {
    expect_walls_project_to(scene(), "red", true);
    expect_walls_project_to(scene(), "green", false);
}

// --fit: whatever the direction, field of view and aspect, every corner of
// the bounds lands inside the image less its margin, and in front of the near
// plane; the bounds fill the image up to the margin on one side at least.
TEST(Framing, TheWholeBoundsFitFromAnyDirectionFieldOfViewAndAspect) {
    const Bounds bounds{{-3.0f, 0.0f, -1.0f}, {5.0f, 4.0f, 2.0f}};
    for (const glm::vec3 forward : {glm::vec3(0, 0, -1), glm::vec3(1, -0.3f, 0.2f), glm::vec3(-0.1f, -1, 0.05f)}) {
        for (const float fov : {18.0f, 45.0f, 120.0f}) {
            for (const float aspect : {0.25f, 1.0f, 3.0f}) {
                const Camera camera = framing_camera(bounds, forward, {0, 1, 0}, glm::radians(fov), aspect);
                EXPECT_NEAR(glm::dot(camera.forward, glm::normalize(forward)), 1.0f, 1e-5f);
                const glm::mat4 clip_from_world = projection_matrix(camera, aspect) * view_matrix(camera);
                float widest = 0.0f;
                for (int c = 0; c < 8; ++c) {
                    const glm::vec3 corner((c & 1) ? bounds.max.x : bounds.min.x, (c & 2) ? bounds.max.y : bounds.min.y,
                                           (c & 4) ? bounds.max.z : bounds.min.z);
                    const glm::vec4 clip = clip_from_world * glm::vec4(corner, 1.0f);
                    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
                    EXPECT_LE(std::abs(ndc.x), 1.0f - framing_margin + 1e-5f) << fov << " " << aspect << " " << c;
                    EXPECT_LE(std::abs(ndc.y), 1.0f - framing_margin + 1e-5f) << fov << " " << aspect << " " << c;
                    EXPECT_GT(ndc.z, 0.0f) << c;
                    EXPECT_LT(ndc.z, 1.0f) << c;
                    widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
                }
                EXPECT_NEAR(widest, 1.0f - framing_margin, 1e-4f) << fov << " " << aspect << ": the nearest fit";
            }
        }
    }
}

}  // namespace
}  // namespace xilight::scene
