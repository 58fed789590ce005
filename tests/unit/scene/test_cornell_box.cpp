// scenes/cornell_box.gltf as loaded: the published geometry, materials and light.
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <map>

namespace xilight::scene {
namespace {

class CornellBox : public ::testing::Test {
protected:
    static void SetUpTestSuite() { scene_ = new Scene(load_gltf(test::source_dir() / "scenes/cornell_box.gltf")); }
    static void TearDownTestSuite() {
        delete scene_;
        scene_ = nullptr;
    }
    static const Scene& scene() { return *scene_; }

    static const Material& material(const std::string& name) {
        for (const Material& m : scene().materials) {
            if (m.name == name) return m;
        }
        throw std::runtime_error("no material " + name);
    }

    // The generator writes one node per surface in this order.
    enum Surface { floor, ceiling, back_wall, green_wall, red_wall, short_block, tall_block, light, surface_count };

    static const Primitive& surface(Surface s) { return scene().primitives.at(std::size_t(s)); }

private:
    static inline Scene* scene_ = nullptr;
};

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

std::array<glm::vec3, 3> corners(const Primitive& primitive, std::size_t triangle) {
    return {primitive.vertices[primitive.indices[3 * triangle]].position,
            primitive.vertices[primitive.indices[3 * triangle + 1]].position,
            primitive.vertices[primitive.indices[3 * triangle + 2]].position};
}

glm::vec3 winding_normal(const std::array<glm::vec3, 3>& c) { return glm::normalize(glm::cross(c[1] - c[0], c[2] - c[0])); }

glm::vec3 centroid(const std::array<glm::vec3, 3>& c) { return (c[0] + c[1] + c[2]) / 3.0f; }

TEST_F(CornellBox, LoadsWithoutWarnings) { EXPECT_TRUE(scene().warnings.empty()) << test::all_warnings(scene()); }

TEST_F(CornellBox, HasTwoTrianglesPerPublishedQuad) {
    ASSERT_EQ(scene().primitives.size(), std::size_t(surface_count));
    // light, floor, ceiling, back, right, left: 6 quads, plus 5 per block.
    const std::map<Surface, std::size_t> quads = {{floor, 1},      {ceiling, 1},     {back_wall, 1}, {green_wall, 1},
                                                  {red_wall, 1},   {short_block, 5}, {tall_block, 5}, {light, 1}};
    std::size_t triangles = 0;
    for (const auto& [s, count] : quads) {
        EXPECT_EQ(surface(s).indices.size(), 6 * count) << s;
        EXPECT_EQ(surface(s).vertices.size(), 4 * count) << s;  // flat normals: four vertices per quad
        triangles += surface(s).indices.size() / 3;
    }
    EXPECT_EQ(triangles, 32u);
}

TEST_F(CornellBox, SurfacesHaveThePublishedMaterials) {
    EXPECT_EQ(scene().materials[surface(floor).material].name, "white");
    EXPECT_EQ(scene().materials[surface(short_block).material].name, "white");
    EXPECT_EQ(scene().materials[surface(red_wall).material].name, "red");
    EXPECT_EQ(scene().materials[surface(green_wall).material].name, "green");
    EXPECT_EQ(scene().materials[surface(light).material].name, "light");
}

TEST_F(CornellBox, MaterialValuesAreMitsubas) {
    expect_near(material("white").base_color, {0.885809f, 0.698859f, 0.666422f}, 1e-6f);
    expect_near(material("green").base_color, {0.105421f, 0.37798f, 0.076425f}, 1e-6f);
    expect_near(material("red").base_color, {0.570068f, 0.0430135f, 0.0443706f}, 1e-6f);
    for (const char* name : {"white", "green", "red", "light"}) {
        EXPECT_EQ(material(name).metallic, 0.0f) << name;
        EXPECT_EQ(material(name).roughness, 1.0f) << name;
        EXPECT_FALSE(material(name).double_sided) << name;
    }
    for (const char* name : {"white", "green", "red"}) EXPECT_FALSE(material(name).is_emissive()) << name;
    expect_near(material("light").emission, {18.387f, 13.9873f, 6.75357f}, 1e-4f);
}

TEST_F(CornellBox, HasOneAreaLightEmittingDown) {
    ASSERT_EQ(scene().lights.size(), 1u);
    const Light& area = scene().lights[0];
    EXPECT_EQ(area.type, LightType::area);
    EXPECT_FALSE(area.is_default);
    expect_near(area.color, {18.387f, 13.9873f, 6.75357f}, 1e-4f);
    expect_near(area.direction, {0.0f, -1.0f, 0.0f}, 1e-6f);
    expect_near(area.position, {278.0f, 548.8f, 279.5f}, 1e-3f);
    ASSERT_EQ(area.triangles.size(), 6u);
    for (std::size_t t = 0; t < 2; ++t) {
        const std::array<glm::vec3, 3> c = {area.triangles[3 * t], area.triangles[3 * t + 1], area.triangles[3 * t + 2]};
        expect_near(winding_normal(c), {0.0f, -1.0f, 0.0f}, 1e-6f);
    }
    // The light knows the primitive that emits it: its triangles, in index order.
    ASSERT_TRUE(area.emitter);
    const Primitive& emitter = scene().primitives.at(*area.emitter);
    EXPECT_TRUE(scene().materials.at(emitter.material).is_emissive());
    ASSERT_EQ(emitter.indices.size(), area.triangles.size());
    for (std::size_t i = 0; i < emitter.indices.size(); ++i)
        EXPECT_EQ(emitter.vertices[emitter.indices[i]].position, area.triangles[i]) << "corner " << i;
}

TEST_F(CornellBox, RoomSurfacesFaceIntoTheRoom) {
    const glm::vec3 room_centre(278.0f, 274.4f, 279.6f);
    for (Surface s : {floor, ceiling, back_wall, green_wall, red_wall, light}) {
        const Primitive& primitive = surface(s);
        for (std::size_t t = 0; t < primitive.indices.size() / 3; ++t) {
            const auto c = corners(primitive, t);
            const glm::vec3 inward = glm::normalize(room_centre - centroid(c));
            EXPECT_GT(glm::dot(winding_normal(c), inward), 0.0f) << s;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 normal = primitive.vertices[primitive.indices[3 * t + k]].normal;
                EXPECT_GT(glm::dot(normal, winding_normal(c)), 0.999f) << s;
            }
        }
    }
}

TEST_F(CornellBox, BlockFacesFaceOutOfTheirBlock) {
    for (Surface s : {short_block, tall_block}) {
        const Primitive& primitive = surface(s);
        glm::vec3 inside(0.0f);
        for (const Vertex& vertex : primitive.vertices) inside += vertex.position;
        inside /= float(primitive.vertices.size());  // the blocks are convex: the mean is inside
        for (std::size_t t = 0; t < primitive.indices.size() / 3; ++t) {
            const auto c = corners(primitive, t);
            EXPECT_GT(glm::dot(winding_normal(c), centroid(c) - inside), 0.0f) << s << " triangle " << t;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 normal = primitive.vertices[primitive.indices[3 * t + k]].normal;
                EXPECT_GT(glm::dot(normal, winding_normal(c)), 0.999f) << s;
            }
        }
    }
}

TEST_F(CornellBox, BoundsAreThePublishedRoom) {
    expect_near(scene().bounds.min, {0.0f, 0.0f, 0.0f}, 1e-4f);
    expect_near(scene().bounds.max, {556.0f, 548.8f, 559.2f}, 1e-4f);
}

}  // namespace
}  // namespace xilight::scene
