// hemisphere_points: a deterministic, area-uniform spiral; tangent_frame:
// a right-handed orthonormal basis around any unit normal.
#include "lighting/hemisphere.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace xilight::lighting {
namespace {

TEST(HemispherePoints, CountUnitLengthAboveHorizon)
{
    for (const std::uint32_t count : {1u, 2u, 36u, 72u, 162u, 648u, 2592u, max_hemisphere_samples}) {
        SCOPED_TRACE(count);
        const std::vector<glm::vec3> points = hemisphere_points(count);
        ASSERT_EQ(points.size(), count);
        for (const glm::vec3& point : points) {
            EXPECT_NEAR(glm::length(point), 1.0f, 1e-6f);
            EXPECT_GT(point.z, 0.0f);
        }
    }
}

TEST(HemispherePoints, EvenlySpreadOverTheArea)
{
    for (const std::uint32_t count : {36u, 162u, 648u, 2592u, max_hemisphere_samples}) {
        SCOPED_TRACE(count);
        const std::vector<glm::vec3> points = hemisphere_points(count);
        glm::dvec3 mean(0.0);
        int upper_half = 0;  // z > 1/2: half the hemisphere's area (Archimedes)
        std::array<int, 4> quadrants{};
        for (const glm::vec3& point : points) {
            mean += glm::dvec3(point) / double(count);
            upper_half += point.z > 0.5f ? 1 : 0;
            ++quadrants[(point.x < 0.0f ? 1 : 0) + (point.y < 0.0f ? 2 : 0)];
        }
        const double tolerance = 1.0 / count;
        EXPECT_NEAR(mean.z, 0.5, tolerance);  // uniform in area <=> z uniform in (0, 1)
        EXPECT_NEAR(mean.x, 0.0, tolerance);
        EXPECT_NEAR(mean.y, 0.0, tolerance);
        EXPECT_NEAR(upper_half, count / 2.0, 1.0);
        for (const int in_quadrant : quadrants)
            EXPECT_NEAR(in_quadrant, count / 4.0, 0.02 * count + 1.0);
    }
}

TEST(HemispherePoints, Deterministic)
{
    EXPECT_EQ(hemisphere_points(648), hemisphere_points(648));
}

TEST(HemispherePoints, RejectsInvalidCounts)
{
    EXPECT_THROW(hemisphere_points(0), std::invalid_argument);
    EXPECT_THROW(hemisphere_points(max_hemisphere_samples + 1), std::invalid_argument);
}

void expect_right_handed_orthonormal(const glm::mat3& frame, glm::vec3 n)
{
    constexpr float tolerance = 1e-5f;
    EXPECT_EQ(frame[2], n);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(glm::length(frame[i]), 1.0f, tolerance);
        EXPECT_NEAR(glm::dot(frame[i], frame[(i + 1) % 3]), 0.0f, tolerance);
    }
    EXPECT_NEAR(glm::determinant(frame), 1.0f, tolerance);
}

TEST(TangentFrame, OrthonormalAtTheAxes)
{
    for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                              glm::vec3(0, 1, 0), glm::vec3(0, -1, 0)}) {
        SCOPED_TRACE(n.x + 2 * n.y + 4 * n.z);
        expect_right_handed_orthonormal(tangent_frame(n), n);
    }
    // n.z = -0: the formula's n.z < 0 variant, still exact.
    const glm::vec3 negative_zero(1.0f, 0.0f, -0.0f);
    expect_right_handed_orthonormal(tangent_frame(negative_zero), negative_zero);
}

TEST(TangentFrame, OrthonormalForRandomAndNearPoleNormals)
{
    std::mt19937 generator(20150801);
    std::normal_distribution<float> gaussian;
    std::vector<glm::vec3> normals;
    for (int i = 0; i < 10000; ++i)
        normals.push_back(glm::normalize(glm::vec3(gaussian(generator), gaussian(generator), gaussian(generator))));
    for (const float tiny : {1e-3f, 1e-5f, 1e-7f})
        for (const float z : {1.0f, -1.0f})
            normals.push_back(glm::normalize(glm::vec3(tiny, -tiny, z)));
    for (const glm::vec3& n : normals)
        expect_right_handed_orthonormal(tangent_frame(n), n);
}

TEST(TangentFrame, MapsTangentSpaceZToTheNormal)
{
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.8f, 0.2f));
    const glm::vec3 mapped = tangent_frame(n) * glm::vec3(0.0f, 0.0f, 1.0f);
    EXPECT_NEAR(glm::length(mapped - n), 0.0f, 1e-7f);
}

}  // namespace
}  // namespace xilight::lighting
