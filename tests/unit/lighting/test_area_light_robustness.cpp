// polygon_form_factor's numerical robustness: scale, points on or very near
// the polygon, degenerate edges.
#include "lighting/area_light.hpp"
#include "reference_integrals.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace xilight::lighting {
namespace {

const std::array<glm::vec3, 4> cornell_light = {
    glm::vec3(343.0f, 548.8f, 227.0f), glm::vec3(343.0f, 548.8f, 332.0f),
    glm::vec3(213.0f, 548.8f, 332.0f), glm::vec3(213.0f, 548.8f, 227.0f)};

// A triangle in general position (no axis-aligned coordinates), emitting
// towards +normal of its right-hand winding.
const std::array<glm::vec3, 3> tilted_triangle = {
    glm::vec3(10.3f, -2.7f, 5.1f), glm::vec3(3.9f, 8.2f, -1.4f), glm::vec3(-6.6f, 1.5f, 7.7f)};

void expect_valid(float value)
{
    EXPECT_TRUE(std::isfinite(value));
    EXPECT_GE(value, 0.0f);
    EXPECT_LE(value, glm::pi<float>());
}

std::vector<glm::vec3> scaled(std::span<const glm::vec3> polygon, float scale)
{
    std::vector<glm::vec3> result;
    for (const glm::vec3& v : polygon)
        result.push_back(v * scale);
    return result;
}

TEST(PolygonFormFactorRobustness, ScaleInvariant)
{
    struct Receiver {
        glm::vec3 p, n;
    };
    const std::array<Receiver, 4> receivers = {
        Receiver{{278.0f, 0.0f, 279.5f}, {0.0f, 1.0f, 0.0f}},                           // under the centre
        Receiver{{30.0f, 0.0f, 530.0f}, {0.0f, 1.0f, 0.0f}},                            // floor corner
        Receiver{{161.0f, 82.5f, 248.5f}, glm::normalize(glm::vec3(-7755, 0, 26070))},  // horizon cuts the light
        Receiver{{278.0f, 548.0f, 279.5f}, glm::normalize(glm::vec3(1.0f, 1.0f, 0.3f))}};  // 0.8 mm below it
    for (const Receiver& receiver : receivers) {
        const float unit = polygon_form_factor(cornell_light, receiver.p, receiver.n);
        ASSERT_GT(unit, 0.0f);
        for (const float scale : {1e-3f, 1e4f}) {
            SCOPED_TRACE(scale);
            const float value = polygon_form_factor(scaled(cornell_light, scale), receiver.p * scale, receiver.n);
            EXPECT_NEAR(value, unit, 1e-5f * unit);
        }
    }
}

TEST(PolygonFormFactorRobustness, VeryCloseToTheLightIsNearlyTheWholeHemisphere)
{
    // 1 µm below the light's centre, facing it: the rectangle covers all but
    // a sliver at the horizon.
    const glm::vec3 centre(278.0f, 548.8f, 279.5f);
    for (const float height : {1e-3f, 1e-2f, 1.0f}) {
        SCOPED_TRACE(height);
        const glm::vec3 p = centre - glm::vec3(0.0f, height, 0.0f);
        const double stored_height = double(centre.y) - double(p.y);  // after float rounding
        const float value = polygon_form_factor(cornell_light, p, {0.0f, 1.0f, 0.0f});
        const double closed_form = test::cosine_weighted_centred_rectangle(130.0, 105.0, stored_height);
        EXPECT_NEAR(value, closed_form, 1e-5 * closed_form);
    }
}

TEST(PolygonFormFactorRobustness, NoNanOnThePolygon)
{
    for (const std::span<const glm::vec3> polygon :
         {std::span<const glm::vec3>(cornell_light), std::span<const glm::vec3>(tilted_triangle)}) {
        glm::vec3 centroid(0.0f);
        for (const glm::vec3& v : polygon)
            centroid += v / float(polygon.size());
        std::vector<glm::vec3> points(polygon.begin(), polygon.end());  // vertices
        for (std::size_t i = 0; i < polygon.size(); ++i)
            points.push_back(0.5f * (polygon[i] + polygon[(i + 1) % polygon.size()]));  // edge midpoints
        points.push_back(centroid);

        const glm::vec3 emitter_normal = glm::normalize(glm::cross(polygon[1] - polygon[0], polygon[2] - polygon[0]));
        const glm::vec3 in_plane = glm::normalize(polygon[1] - polygon[0]);
        for (const glm::vec3& p : points)
            for (const glm::vec3& n : {emitter_normal, -emitter_normal, in_plane, -in_plane,
                                       glm::normalize(in_plane - emitter_normal)})
                expect_valid(polygon_form_factor(polygon, p, n));
    }
}

TEST(PolygonFormFactorRobustness, NearlyOnTheTiltedPlaneStaysValid)
{
    const glm::vec3 centroid = (tilted_triangle[0] + tilted_triangle[1] + tilted_triangle[2]) / 3.0f;
    const glm::vec3 normal =
        glm::normalize(glm::cross(tilted_triangle[1] - tilted_triangle[0], tilted_triangle[2] - tilted_triangle[0]));
    for (const float offset : {1e-7f, 1e-6f, 1e-5f, 1e-4f, 1e-3f}) {
        SCOPED_TRACE(offset);
        const float value = polygon_form_factor(tilted_triangle, centroid + offset * normal, -normal);
        expect_valid(value);
        if (offset >= 1e-4f) {  // facing the triangle from just in front of it
            EXPECT_GT(value, 0.99f * glm::pi<float>());
        }
        if (offset >= 1e-5f) {  // beyond the float resolution of coordinates ~10: behind it
            EXPECT_EQ(polygon_form_factor(tilted_triangle, centroid - offset * normal, -normal), 0.0f);
        }
    }
}

TEST(PolygonFormFactorRobustness, DegenerateEdgesChangeNothing)
{
    const glm::vec3 p(100.0f, 0.0f, 100.0f);
    const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 3.0f, 1.0f));
    const float quad = polygon_form_factor(cornell_light, p, n);

    // A repeated vertex and a vertex a hair's width from its neighbour.
    const std::vector<glm::vec3> repeated = {cornell_light[0], cornell_light[1], cornell_light[1],
                                             cornell_light[2], cornell_light[3]};
    const std::vector<glm::vec3> near_duplicate = {cornell_light[0], cornell_light[1],
                                                   cornell_light[1] + glm::vec3(-1e-4f, 0.0f, 0.0f),
                                                   cornell_light[2], cornell_light[3]};
    EXPECT_NEAR(polygon_form_factor(repeated, p, n), quad, 1e-6f * quad);
    EXPECT_NEAR(polygon_form_factor(near_duplicate, p, n), quad, 1e-5f * quad);
}

TEST(PolygonFormFactorRobustness, DegeneratePolygonsReceiveNothing)
{
    const glm::vec3 p(278.0f, 0.0f, 279.5f);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const std::array<glm::vec3, 3> collinear = {cornell_light[0], cornell_light[1], 2.0f * cornell_light[1] - cornell_light[0]};
    const std::array<glm::vec3, 3> one_point = {cornell_light[0], cornell_light[0], cornell_light[0]};
    EXPECT_EQ(polygon_form_factor(collinear, p, up), 0.0f);
    EXPECT_EQ(polygon_form_factor(one_point, p, up), 0.0f);
    EXPECT_EQ(polygon_form_factor(std::span(cornell_light).first(2), p, up), 0.0f);
}

TEST(PolygonFormFactorRobustness, SmallAndFarMatchesPointApproximation)
{
    // A unit square 1000 units away: ≈ A / d², the regime where the edge terms
    // (~1e-3 each) cancel down to a ~1e-6 sum in float.
    const float distance = 1000.0f;
    const float value = polygon_form_factor(
        std::array{glm::vec3(0.5f, -0.5f, distance), glm::vec3(-0.5f, -0.5f, distance),
                   glm::vec3(-0.5f, 0.5f, distance), glm::vec3(0.5f, 0.5f, distance)},
        glm::vec3(0.0f), {0.0f, 0.0f, 1.0f});
    const double closed_form = test::cosine_weighted_centred_rectangle(1.0, 1.0, distance);
    EXPECT_NEAR(value, closed_form, 1e-3 * closed_form);
}

TEST(PolygonFormFactorRobustness, NonFiniteInputGivesZero)
{
    const float nan = std::nanf("");
    EXPECT_EQ(polygon_form_factor(cornell_light, {nan, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}), 0.0f);
    EXPECT_EQ(polygon_form_factor(cornell_light, {278.0f, 0.0f, 279.5f}, {nan, nan, nan}), 0.0f);
}

}  // namespace
}  // namespace xilight::lighting
