// polygon_form_factor against independent integrals: the Cornell box light
// seen from the room's surfaces, and textbook closed forms.
#include "lighting/area_light.hpp"
#include "reference_integrals.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace xilight::lighting {
namespace {

// The published light quad (cornell-box.md), counter-clockwise seen from
// below, so it emits downwards (-y).
const std::array<glm::vec3, 4> cornell_light = {
    glm::vec3(343.0f, 548.8f, 227.0f), glm::vec3(343.0f, 548.8f, 332.0f),
    glm::vec3(213.0f, 548.8f, 332.0f), glm::vec3(213.0f, 548.8f, 227.0f)};

// Midpoint-rule reference over the light; 1024² cells put its error far below
// float rounding (cells of 0.13 x 0.1 mm seen from >= 165 mm away).
double reference_cornell(glm::vec3 p, glm::vec3 n)
{
    const glm::dvec3 corner = cornell_light[0];
    return test::cosine_weighted_parallelogram(corner, glm::dvec3(cornell_light[1]) - corner,
                                               glm::dvec3(cornell_light[3]) - corner, p, n, 1024);
}

void expect_relative_near(double actual, double expected, double tolerance)
{
    EXPECT_NEAR(actual, expected, tolerance * std::abs(expected))
        << "relative error " << std::abs(actual - expected) / std::abs(expected);
}

// Measured: ~3e-8 (the float result's rounding) where the integrand is
// smooth, ~5e-7 where the horizon's kink limits the midpoint rule.
constexpr double quadrature_tolerance = 2e-6;

TEST(PolygonFormFactor, CornellLightFromFloorPoints)
{
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    for (const glm::vec3 p : {glm::vec3(278.0f, 0.0f, 279.5f), glm::vec3(100.0f, 0.0f, 100.0f),
                              glm::vec3(500.0f, 0.0f, 500.0f), glm::vec3(30.0f, 0.0f, 530.0f),
                              glm::vec3(278.0f, 0.0f, 10.0f)}) {
        SCOPED_TRACE(p.x);
        SCOPED_TRACE(p.z);
        expect_relative_near(polygon_form_factor(cornell_light, p, up), reference_cornell(p, up),
                             quadrature_tolerance);
    }
}

TEST(PolygonFormFactor, CornellLightFromWallPoints)
{
    const glm::vec3 back_wall(278.0f, 400.0f, 559.2f);
    const glm::vec3 red_wall(554.0f, 274.0f, 280.0f);
    const glm::vec3 green_wall(0.0f, 100.0f, 50.0f);
    const glm::vec3 towards_back(0.0f, 0.0f, -1.0f);
    const glm::vec3 towards_red(-1.0f, 0.0f, 0.0f);
    const glm::vec3 towards_green(1.0f, 0.0f, 0.0f);
    expect_relative_near(polygon_form_factor(cornell_light, back_wall, towards_back),
                         reference_cornell(back_wall, towards_back), quadrature_tolerance);
    expect_relative_near(polygon_form_factor(cornell_light, red_wall, towards_red),
                         reference_cornell(red_wall, towards_red), quadrature_tolerance);
    expect_relative_near(polygon_form_factor(cornell_light, green_wall, towards_green),
                         reference_cornell(green_wall, towards_green), quadrature_tolerance);
}

// Block sides whose planes cut through the light: only part of it is above
// the receiver's horizon, so the polygon must be clipped.
TEST(PolygonFormFactor, CornellLightClippedByBlockSideHorizon)
{
    struct Side {
        glm::vec3 a, b, c, d;
    };
    const std::array<Side, 2> sides = {
        Side{{240, 0, 272}, {240, 165, 272}, {82, 165, 225}, {82, 0, 225}},    // short block
        Side{{314, 0, 456}, {314, 330, 456}, {265, 330, 296}, {265, 0, 296}}};  // tall block
    for (const Side& side : sides) {
        const glm::vec3 centre = 0.25f * (side.a + side.b + side.c + side.d);
        const glm::vec3 n = glm::normalize(glm::cross(side.b - side.a, side.c - side.b));
        int corners_above = 0;
        for (const glm::vec3& corner : cornell_light)
            corners_above += glm::dot(n, corner - centre) > 0.0f ? 1 : 0;
        ASSERT_GT(corners_above, 0);
        ASSERT_LT(corners_above, 4) << "the side's plane must cut through the light";

        const double clipped = polygon_form_factor(cornell_light, centre, n);
        EXPECT_GT(clipped, 0.0);
        expect_relative_near(clipped, reference_cornell(centre, n), quadrature_tolerance);
    }
}

TEST(PolygonFormFactor, CornellLightFromUnderItsCentreMatchesClosedForm)
{
    const glm::vec3 p(278.0f, 0.0f, 279.5f);
    const double closed_form = test::cosine_weighted_centred_rectangle(130.0, 105.0, 548.8);
    expect_relative_near(polygon_form_factor(cornell_light, p, {0.0f, 1.0f, 0.0f}), closed_form, 1e-5);
    // The quadrature agrees with the closed form, which validates it too.
    expect_relative_near(reference_cornell(p, {0.0f, 1.0f, 0.0f}), closed_form, 1e-7);
}

std::array<glm::vec3, 4> centred_square(float half_side, float height)
{
    // Counter-clockwise seen from below (z < height): emits towards -z.
    return {glm::vec3(half_side, -half_side, height), glm::vec3(-half_side, -half_side, height),
            glm::vec3(-half_side, half_side, height), glm::vec3(half_side, half_side, height)};
}

TEST(PolygonFormFactor, LargeSquareAboveApproachesPi)
{
    const glm::vec3 origin(0.0f);
    const glm::vec3 up(0.0f, 0.0f, 1.0f);
    float previous = 0.0f;
    for (const float half_side : {1.0f, 10.0f, 100.0f, 1000.0f, 1e4f}) {
        SCOPED_TRACE(half_side);
        const float value = polygon_form_factor(centred_square(half_side, 1.0f), origin, up);
        expect_relative_near(value, test::cosine_weighted_centred_rectangle(2.0 * half_side, 2.0 * half_side, 1.0),
                             1e-5);
        EXPECT_GE(value, previous);
        previous = value;
    }
    EXPECT_NEAR(previous, glm::pi<float>(), 1e-6);
}

TEST(PolygonFormFactor, RegularPolygonApproachesDisk)
{
    const double height = 2.0;
    const double circumradius = 3.0;
    for (const int sides : {8, 64, 512}) {
        SCOPED_TRACE(sides);
        std::vector<glm::vec3> polygon;
        for (int i = 0; i < sides; ++i) {
            const double angle = -2.0 * glm::pi<double>() * i / sides;  // clockwise from above: emits down
            polygon.emplace_back(float(circumradius * std::cos(angle)), float(circumradius * std::sin(angle)),
                                 float(height));
        }
        const double value = polygon_form_factor(polygon, glm::vec3(0.0f), {0.0f, 0.0f, 1.0f});
        // Between the inscribed and the circumscribed disk.
        const double apothem = circumradius * std::cos(glm::pi<double>() / sides);
        EXPECT_GT(value, test::cosine_weighted_disk(apothem, height));
        EXPECT_LT(value, test::cosine_weighted_disk(circumradius, height));
    }
}

TEST(PolygonFormFactor, PointBehindEmitterReceivesNothing)
{
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0)}) {
        EXPECT_EQ(polygon_form_factor(cornell_light, {278.0f, 600.0f, 279.5f}, n), 0.0f);
        EXPECT_EQ(polygon_form_factor(cornell_light, {100.0f, 548.9f, 100.0f}, n), 0.0f);
    }
}

TEST(PolygonFormFactor, PointOnEmitterPlaneReceivesNothing)
{
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1, -1, 0))}) {
        EXPECT_EQ(polygon_form_factor(cornell_light, {100.0f, 548.8f, 100.0f}, n), 0.0f);  // ceiling
        EXPECT_EQ(polygon_form_factor(cornell_light, {278.0f, 548.8f, 279.5f}, n), 0.0f);  // light centre
    }
}

TEST(PolygonFormFactor, PointFacingAwayReceivesNothing)
{
    EXPECT_EQ(polygon_form_factor(cornell_light, {278.0f, 0.0f, 279.5f}, {0.0f, -1.0f, 0.0f}), 0.0f);
}

TEST(TriangleListFormFactor, SplitLightEqualsQuad)
{
    const std::vector<glm::vec3> triangles = {cornell_light[0], cornell_light[1], cornell_light[2],
                                              cornell_light[0], cornell_light[2], cornell_light[3]};
    for (const glm::vec3 p : {glm::vec3(278.0f, 0.0f, 279.5f), glm::vec3(30.0f, 200.0f, 530.0f)}) {
        const glm::vec3 n = glm::normalize(glm::vec3(278.0f, 548.8f, 279.5f) - p);
        expect_relative_near(triangle_list_form_factor(triangles, p, n), polygon_form_factor(cornell_light, p, n),
                             1e-5);
    }
    EXPECT_EQ(triangle_list_form_factor({}, glm::vec3(0.0f), {0.0f, 1.0f, 0.0f}), 0.0f);
}

TEST(TriangleListFormFactor, RejectsIncompleteTriangles)
{
    EXPECT_THROW(triangle_list_form_factor(std::span(cornell_light), glm::vec3(0.0f), {0.0f, 1.0f, 0.0f}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace xilight::lighting
