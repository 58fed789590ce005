// Which lights can cast a shadow (lighting/shadow_casting.hpp): scenes where
// nothing can stand between the light and a lit point are proven so, and
// every scene with an occluder is not.
#include "lighting/shadow_casting.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace xilight::lighting {
namespace {

using scene::LightType;

// A quad with corners a, b, c, d (counter-clockwise seen from its front),
// flat-shaded, of material `material`.
scene::Primitive quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, std::uint32_t material = 0) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    scene::Primitive p;
    for (const glm::vec3& corner : {a, b, c, d}) {
        scene::Vertex v{};
        v.position = corner;
        v.normal = n;
        p.vertices.push_back(v);
    }
    p.indices = {0, 1, 2, 0, 2, 3};
    p.material = material;
    return p;
}

// The six faces of the box [lo, hi], facing out (or in, for a room).
std::vector<scene::Primitive> box(glm::vec3 lo, glm::vec3 hi, bool facing_in = false) {
    const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                            {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    std::vector<scene::Primitive> result;
    for (const auto& f : faces) {
        result.push_back(facing_in ? quad(c[f[3]], c[f[2]], c[f[1]], c[f[0]]) : quad(c[f[0]], c[f[1]], c[f[2]], c[f[3]]));
    }
    return result;
}

scene::Scene scene_of(std::vector<scene::Primitive> primitives, bool double_sided = false) {
    scene::Scene s;
    scene::Material m;
    m.double_sided = double_sided;
    s.materials = {m};
    s.primitives = std::move(primitives);
    s.bounds = {glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
    for (const auto& p : s.primitives) {
        for (const auto& v : p.vertices) {
            s.bounds.min = glm::min(s.bounds.min, v.position);
            s.bounds.max = glm::max(s.bounds.max, v.position);
        }
    }
    return s;
}

scene::Light point_at(glm::vec3 position) {
    scene::Light l;
    l.type = LightType::point;
    l.position = position;
    return l;
}

scene::Light sun(glm::vec3 direction) {
    scene::Light l;
    l.type = LightType::directional;
    l.direction = glm::normalize(direction);
    return l;
}

// A square emitter of half-size h at height y, facing down.
scene::Light ceiling_light(float y, float h) {
    scene::Light l;
    l.type = LightType::area;
    l.position = {0.0f, y, 0.0f};
    l.direction = {0.0f, -1.0f, 0.0f};
    const glm::vec3 a{-h, y, -h}, b{h, y, -h}, c{h, y, h}, d{-h, y, h};
    l.triangles = {a, b, c, a, c, d};
    return l;
}

std::vector<scene::Primitive> operator+(std::vector<scene::Primitive> a, const std::vector<scene::Primitive>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const scene::Primitive ground = quad({-5, 0, 5}, {5, 0, 5}, {5, 0, -5}, {-5, 0, -5});

TEST(ShadowCasting, NothingStandsInAConvexRoomLitFromInside) {
    const scene::Scene room = scene_of(box({-1, 0, -1}, {1, 2, 1}, true));
    EXPECT_EQ(shadow_casting(room, point_at({0.3f, 1.5f, -0.2f})), ShadowCasting::none);
    // An emitter in the ceiling's plane, as the Cornell box's.
    EXPECT_EQ(shadow_casting(room, ceiling_light(2.0f, 0.25f)), ShadowCasting::none);
}

TEST(ShadowCasting, APlaneShadowsNothingUnderAnyLight) {
    const scene::Scene plane = scene_of({ground});
    EXPECT_EQ(shadow_casting(plane, point_at({1, 3, 0})), ShadowCasting::none);
    EXPECT_EQ(shadow_casting(plane, sun({0.3f, -1.0f, 0.2f})), ShadowCasting::none);
    EXPECT_EQ(shadow_casting(plane, ceiling_light(3.0f, 1.0f)), ShadowCasting::none);
    // Lit from below, double-sided: still nothing between.
    EXPECT_EQ(shadow_casting(scene_of({ground}, true), point_at({1, -3, 0})), ShadowCasting::none);
}

TEST(ShadowCasting, AFlatFacedConvexObjectShadowsOnlyItsUnlitSide) {
    const scene::Scene cube = scene_of(box({-1, -1, -1}, {1, 1, 1}));
    EXPECT_EQ(shadow_casting(cube, sun({-0.4f, -1.0f, -0.6f})), ShadowCasting::none);
    EXPECT_EQ(shadow_casting(cube, point_at({3, 2, 1})), ShadowCasting::none);
}

TEST(ShadowCasting, ARotatedSplitQuadDoesNotShadowItselfByRounding) {
    // Two triangles in one plane at an odd angle: their corners lie a float
    // rounding off each other's plane.
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.7137f, glm::normalize(glm::vec3(0.3f, 0.9f, -0.4f)));
    scene::Primitive tilted = ground;
    for (auto& v : tilted.vertices) {
        v.position = glm::vec3(turn * glm::vec4(v.position * 1234.567f + glm::vec3(0.1f, 0.2f, 0.3f), 1.0f));
        v.normal = glm::normalize(glm::mat3(turn) * v.normal);
    }
    const scene::Scene scene = scene_of({tilted});
    EXPECT_EQ(shadow_casting(scene, point_at(glm::mat3(turn) * glm::vec3(10, 4000, 30))), ShadowCasting::none);
}

TEST(ShadowCasting, AnOccluderAboveAReceiverCanShadowIt) {
    const scene::Scene on_ground = scene_of(std::vector{ground} + box({-1, 0, -1}, {1, 2, 1}));
    EXPECT_EQ(shadow_casting(on_ground, sun({-0.4f, -1.0f, -0.6f})), ShadowCasting::possible);
    EXPECT_EQ(shadow_casting(on_ground, point_at({3, 4, 1})), ShadowCasting::possible);
    EXPECT_EQ(shadow_casting(on_ground, ceiling_light(4.0f, 0.5f)), ShadowCasting::possible);
    // A single-sided plate seen from behind blocks the light too.
    const scene::Scene plate = scene_of({ground, quad({-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1})});
    EXPECT_EQ(shadow_casting(plate, point_at({0, 3, 0})), ShadowCasting::possible);
}

TEST(ShadowCasting, AWallBetweenTwoRoomsCanShadowTheFarRoom) {
    const scene::Scene rooms = scene_of(box({-2, 0, -1}, {2, 2, 1}, true) +
                                        std::vector{quad({0, 0, 1}, {0, 0, -1}, {0, 2, -1}, {0, 2, 1})});
    EXPECT_EQ(shadow_casting(rooms, point_at({-1, 1.5f, 0})), ShadowCasting::possible);
}

TEST(ShadowCasting, SmoothNormalsLightASpherePastItsTerminator) {
    // A cube with normals pointing out of its corners, as a coarse sphere's:
    // faces turned a little away from the light are still shaded lit there,
    // and only the shadow map darkens them.
    std::vector<scene::Primitive> faces = box({-1, -1, -1}, {1, 1, 1});
    for (auto& f : faces)
        for (auto& v : f.vertices) v.normal = glm::normalize(v.position);
    EXPECT_EQ(shadow_casting(scene_of(faces), sun({0.0f, -1.0f, -0.05f})), ShadowCasting::possible);
}

TEST(ShadowCasting, TooManyTrianglesAreLeftUncheckedAndKeepTheirMaps) {
    std::vector<scene::Primitive> tiles;
    for (int x = 0; x < 64; ++x)
        for (int z = 0; z < 40; ++z)
            tiles.push_back(quad({float(x), 0, float(z + 1)}, {float(x + 1), 0, float(z + 1)}, {float(x + 1), 0, float(z)},
                                 {float(x), 0, float(z)}));
    ASSERT_GT(std::uint64_t(tiles.size() * 2) * (tiles.size() * 2), max_shadow_pair_tests);
    EXPECT_EQ(shadow_casting(scene_of(tiles), sun({0.1f, -1.0f, 0.2f})), ShadowCasting::unchecked);
}

}  // namespace
}  // namespace xilight::lighting
