// area_light_samples: points on the emitter, an equal share of its area each,
// spread so that any part of the emitter gets points in proportion to its area.
#include "lighting/light_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace xilight::lighting {
namespace {

// A 2 x 1 rectangle in the plane y = 1 as two triangles, and a small
// triangle beside it, a quarter of the rectangle's area.
const std::vector<glm::vec3> emitter = {
    {0.0f, 1.0f, 0.0f}, {2.0f, 1.0f, 0.0f}, {2.0f, 1.0f, 1.0f},
    {0.0f, 1.0f, 0.0f}, {2.0f, 1.0f, 1.0f}, {0.0f, 1.0f, 1.0f},
    {3.0f, 1.0f, 0.0f}, {4.0f, 1.0f, 0.0f}, {3.0f, 1.0f, 1.0f},
};

bool in_rectangle(glm::vec3 p) { return p.x >= 0.0f && p.x <= 2.0f && p.z >= 0.0f && p.z <= 1.0f; }
bool in_small_triangle(glm::vec3 p) { return p.x >= 3.0f && p.z >= 0.0f && (p.x - 3.0f) + p.z <= 1.0f + 1e-6f; }

TEST(AreaLightSamples, EveryPointLiesOnTheEmitter)
{
    for (const std::uint32_t count : {1u, 2u, 9u, 16u, max_light_samples}) {
        SCOPED_TRACE(count);
        const std::vector<glm::vec3> points = area_light_samples(emitter, count);
        ASSERT_EQ(points.size(), count);
        for (const glm::vec3& p : points) {
            EXPECT_FLOAT_EQ(p.y, 1.0f);
            EXPECT_TRUE(in_rectangle(p) || in_small_triangle(p)) << p.x << ", " << p.z;
        }
    }
}

// The rectangle holds 4/5 of the area: about 16 of 20 points; each half of
// it (split at x = 1, across its triangles) about 8; their mean is near its centre.
TEST(AreaLightSamples, PartsOfTheEmitterGetPointsInProportionToTheirArea)
{
    const std::vector<glm::vec3> points = area_light_samples(emitter, 20);
    int rectangle = 0, left_half = 0;
    glm::vec3 mean(0.0f);
    for (const glm::vec3& p : points) {
        rectangle += in_rectangle(p);
        left_half += in_rectangle(p) && p.x < 1.0f;
        if (in_rectangle(p)) mean += p / 16.0f;
    }
    EXPECT_NEAR(rectangle, 16, 1);
    EXPECT_NEAR(left_half, 8, 1);
    EXPECT_NEAR(mean.x, 1.0f, 0.1f);
    EXPECT_NEAR(mean.z, 0.5f, 0.05f);
}

// Occluders' edges tend to run along the light's sides: cut a square light
// into `count` equal strips along either side, and each strip holds exactly
// one point, so that an edge along a side never flips two points at once.
TEST(AreaLightSamples, EachStripAlongEitherSideHoldsOnePoint)
{
    const std::vector<glm::vec3> square = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 1.0f},
                                           {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}};
    for (const std::uint32_t count : {4u, 9u, 16u, 25u, max_light_samples}) {
        SCOPED_TRACE(count);
        std::vector<int> along_x(count, 0), along_z(count, 0);
        for (const glm::vec3& p : area_light_samples(square, count)) {
            ++along_x[std::min<std::uint32_t>(count - 1, static_cast<std::uint32_t>(p.x * count))];
            ++along_z[std::min<std::uint32_t>(count - 1, static_cast<std::uint32_t>(p.z * count))];
        }
        for (std::uint32_t s = 0; s < count; ++s) {
            EXPECT_EQ(along_x[s], 1) << "strip " << s << " across x";
            EXPECT_EQ(along_z[s], 1) << "strip " << s << " across z";
        }
    }
}

// The soft test asks the four outermost points first and trusts them when
// they agree: from 5 points on, one lies within 2/count of each corner.
TEST(AreaLightSamples, APointNearEachCorner)
{
    const std::vector<glm::vec3> square = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 1.0f},
                                           {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}};
    for (const std::uint32_t count : {5u, 16u, max_light_samples}) {
        SCOPED_TRACE(count);
        const std::vector<glm::vec3> points = area_light_samples(square, count);
        for (const glm::vec3 corner : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 1)}) {
            float nearest = 2.0f;
            for (const glm::vec3& p : points) nearest = std::min(nearest, std::max(std::abs(p.x - corner.x), std::abs(p.z - corner.z)));
            EXPECT_LE(nearest, 2.0f / static_cast<float>(count)) << corner.x << ", " << corner.z;
        }
    }
}

TEST(AreaLightSamples, DeterministicAndDistinct)
{
    const std::vector<glm::vec3> a = area_light_samples(emitter, 16), b = area_light_samples(emitter, 16);
    EXPECT_EQ(a, b);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = i + 1; j < a.size(); ++j) EXPECT_GT(glm::distance(a[i], a[j]), 0.05f) << i << ", " << j;
}

TEST(AreaLightSamples, RefusesNoPointsTooManyAndNoArea)
{
    EXPECT_THROW(area_light_samples(emitter, 0), std::invalid_argument);
    EXPECT_THROW(area_light_samples(emitter, max_light_samples + 1), std::invalid_argument);
    const std::vector<glm::vec3> line = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}};
    EXPECT_THROW(area_light_samples(line, 4), std::invalid_argument);
}

// A ball light's outline: a fan around the centre, across the axis, wound
// counter-clockwise seen from where the axis points, of about the disc's area.
TEST(DiscTriangles, AFanAcrossTheAxisOfTheDiscsArea) {
    const glm::vec3 centre(1.0f, 2.0f, 3.0f), axis = glm::normalize(glm::vec3(0.2f, -1.0f, 0.3f));
    const std::vector<glm::vec3> fan = disc_triangles(centre, axis, 0.5f, 64);
    ASSERT_EQ(fan.size(), 3u * 64u);
    float area = 0.0f;
    for (std::size_t t = 0; t < fan.size(); t += 3) {
        const glm::vec3 n = glm::cross(fan[t + 1] - fan[t], fan[t + 2] - fan[t]);
        EXPECT_GT(glm::dot(n, axis), 0.0f);
        EXPECT_NEAR(glm::dot(fan[t + 1] - centre, axis), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::length(fan[t + 1] - centre), 0.5f, 1e-5f);
        area += 0.5f * glm::length(n);
    }
    EXPECT_NEAR(area, 3.14159265f * 0.25f, 0.002f * 3.14159265f * 0.25f);  // 64 sides: 0.16% short
}

}  // namespace
}  // namespace xilight::lighting
