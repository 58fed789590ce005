// KHR_materials_ior and KHR_materials_specular in brdf.glsl
// (gltf_specular_brdf), compiled as C++:
// - glTF's defaults (f0 0.04, specular 1) are gltf_brdf exactly, so materials
//   without the extensions render as before;
// - white furnace: a white dielectric of any ior from 1.2 to 2.5 and any
//   specular strength and colour reflects at most all of a uniform
//   environment seen up to 50 degrees from the normal (beyond, the base
//   specification's own layering exceeds it: test_brdf.cpp);
// - specular 0 leaves the Lambertian diffuse alone: albedo 1.
#include "hemisphere_integrals.hpp"
#include "lighting/brdf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace xilight::lighting {
namespace {

using namespace test;

double albedo(glm::vec3 dielectric_f0, float specular, float roughness, double theta)
{
    return directional_albedo(
        [&](glm::vec3 n, glm::vec3 l, glm::vec3 v) {
            return shading::gltf_specular_brdf(glm::vec3(1.0f), 0.0f, roughness, dielectric_f0, specular, n, l, v);
        },
        {reference_alpha(roughness)}, theta).x;
}

glm::vec3 f0_of_ior(float ior, glm::vec3 colour)
{
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return glm::min(r * r * colour, glm::vec3(1.0f));
}

TEST(SpecularExtensions, GltfDefaultsAreTheBaseBrdfExactly)
{
    const glm::vec3 n(0, 0, 1);
    for (const double theta_l : {0.0, 40.0, 85.0}) {
        for (const double theta_v : {0.0, 60.0}) {
            const glm::vec3 l(view_at(theta_l)), v(glm::vec3(-1, 1, 1) * glm::vec3(view_at(theta_v)));
            for (const float metallic : {0.0f, 0.4f, 1.0f}) {
                EXPECT_EQ(shading::gltf_brdf(glm::vec3(0.7f, 0.4f, 0.1f), metallic, 0.4f, n, l, v),
                          shading::gltf_specular_brdf(glm::vec3(0.7f, 0.4f, 0.1f), metallic, 0.4f, glm::vec3(0.04f), 1.0f, n, l, v));
            }
        }
    }
}

TEST(SpecularExtensionsFurnace, AWhiteDielectricReflectsAtMostEverything)
{
    double most = 0.0;
    for (const float ior : {1.2f, 1.5f, 2.5f}) {
        for (const glm::vec3 colour : {glm::vec3(1.0f), glm::vec3(1.0f, 0.5f, 0.2f)}) {
            for (const float specular : {0.0f, 0.5f, 1.0f}) {
                for (const float roughness : {0.1f, 0.5f, 1.0f}) {
                    for (const double theta : {0.0, 30.0, 50.0}) {
                        const double a = albedo(f0_of_ior(ior, colour), specular, roughness, theta);
                        EXPECT_LE(a, 1.01) << ior << " " << specular << " " << roughness << " " << theta;
                        most = std::max(most, a);
                    }
                }
            }
        }
    }
    std::printf("white dielectric, ior 1.2 to 2.5, specular 0 to 1: largest albedo %.4f up to 50 degrees\n", most);
}

TEST(SpecularExtensions, NoSpecularLeavesTheLambertianDiffuse)
{
    for (const double theta : {0.0, 45.0, 80.0}) EXPECT_NEAR(albedo(f0_of_ior(2.0f, glm::vec3(1.0f)), 0.0f, 0.3f, theta), 1.0, 0.002);
    EXPECT_EQ(shading::gltf_specular_weight(0.0f, 1.0f), 1.0f) << "a metal keeps its lobe";
    EXPECT_EQ(shading::gltf_specular_weight(1.0f, 0.3f), 1.0f) << "glTF's default weight is exactly 1";
}

}  // namespace
}  // namespace xilight::lighting
