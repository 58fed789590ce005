// The fixed blend weights of a probe's irradiance tile (gi/probe_blend.hpp).
#include "gi/octahedral.hpp"
#include "gi/probe_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace xilight::gi {
namespace {

constexpr std::uint32_t interior = 6;

// What gi_blend.comp computed before the weights were fixed: every ray, cosine-weighted.
glm::vec3 blended_directly(const std::vector<glm::vec3>& directions, const std::vector<glm::vec3>& radiance, glm::vec3 n) {
    glm::vec3 sum(0.0f);
    float total = 0.0f;
    for (std::size_t k = 0; k < directions.size(); ++k) {
        const float c = std::max(glm::dot(n, directions[k]), 0.0f);
        sum += c * radiance[k];
        total += c;
    }
    return std::numbers::pi_v<float> * sum / total;
}

glm::vec3 blended(const std::vector<BlendTerm>& terms, std::size_t rays, std::uint32_t texel,
                  const std::vector<glm::vec3>& radiance) {
    glm::vec3 e(0.0f);
    for (std::size_t j = 0; j < rays; ++j) {
        const BlendTerm& term = terms[texel * rays + j];
        if (term.ray == end_of_terms) break;
        e += term.weight * radiance[term.ray];
    }
    return e;
}

TEST(ProbeBlend, EachTexelSumsTheRaysOfItsHemisphereInOrderWithWeightsAddingUpToPi) {
    for (std::uint32_t rays : {16u, 256u, 1024u}) {
        const std::vector<glm::vec3> directions = sphere_directions(rays);
        const std::vector<BlendTerm> terms = blend_terms(directions, interior);
        ASSERT_EQ(terms.size(), std::size_t{interior} * interior * rays);
        for (std::uint32_t y = 0; y < interior; ++y) {
            for (std::uint32_t x = 0; x < interior; ++x) {
                const glm::vec3 n = texel_direction(x, y, interior);
                const std::uint32_t texel = y * interior + x;
                float total = 0.0f;
                std::size_t count = 0, expected = 0;
                std::uint32_t previous = 0;
                for (std::size_t j = 0; j < rays && terms[texel * rays + j].ray != end_of_terms; ++j) {
                    const BlendTerm& term = terms[texel * rays + j];
                    EXPECT_GT(glm::dot(n, directions[term.ray]), 0.0f) << "only the texel's hemisphere";
                    if (count > 0) {
                        EXPECT_GT(term.ray, previous) << "in ray order";
                    }
                    previous = term.ray;
                    total += term.weight;
                    ++count;
                }
                for (const glm::vec3& d : directions) expected += glm::dot(n, d) > 0.0f;
                EXPECT_EQ(count, expected) << rays << " rays, texel " << texel;
                EXPECT_NEAR(total, std::numbers::pi_v<float>, 1e-5f) << "uniform radiance L gives pi L";
            }
        }
    }
}

TEST(ProbeBlend, TheFixedWeightsGiveWhatTheCosineWeightedSumOfEveryRayGives) {
    const std::uint32_t rays = 256;
    const std::vector<glm::vec3> directions = sphere_directions(rays);
    const std::vector<BlendTerm> terms = blend_terms(directions, interior);
    std::vector<glm::vec3> radiance;
    for (std::uint32_t k = 0; k < rays; ++k) {
        // Smooth and sharp radiance: a gradient, and a bright patch.
        const glm::vec3 d = directions[k];
        radiance.push_back(glm::vec3(0.5f + 0.5f * d.x, 0.2f, d.z > 0.8f ? 20.0f : 0.1f));
    }
    for (std::uint32_t texel = 0; texel < interior * interior; ++texel) {
        const glm::vec3 n = texel_direction(texel % interior, texel / interior, interior);
        const glm::vec3 direct = blended_directly(directions, radiance, n), fixed = blended(terms, rays, texel, radiance);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(fixed[c], direct[c], 1e-5f * std::max(1.0f, direct[c])) << texel;
    }
}

}  // namespace
}  // namespace xilight::gi
