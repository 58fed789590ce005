// KHR_materials_sheen in brdf.glsl, compiled as C++:
// - a black sheen colour is the layer below exactly, so materials without a
//   sheen render as before;
// - gltf_sheen_albedo, a table, is the sheen lobe's integrated directional
//   albedo within 0.01 off the table's grid;
// - white furnace: a white glTF surface under a white sheen of any roughness
//   reflects at most all of a uniform environment, and for a white Lambertian
//   layer the split the forward pass uses for ambient light (the layer times
//   gltf_sheen_ambient_weight, plus the sheen's albedo) is the integrated
//   albedo of gltf_sheen_over.
#include "hemisphere_integrals.hpp"
#include "lighting/brdf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace xilight::lighting {
namespace {

using namespace test;

double sheen_lobe_albedo(float sheen_roughness, double theta)
{
    return directional_albedo(
               [&](glm::vec3 n, glm::vec3 l, glm::vec3 v) {
                   return glm::vec3(shading::gltf_sheen_lobe(sheen_roughness, n, l, v));
               },
               {}, theta, lattice_17711)
        .x;
}

TEST(Sheen, ABlackSheenIsTheLayerBelowExactly)
{
    const glm::vec3 n(0, 0, 1);
    for (const double theta_l : {0.0, 30.0, 60.0, 89.0}) {
        for (const double theta_v : {0.0, 45.0, 80.0}) {
            const glm::vec3 l(view_at(theta_l)), v(glm::vec3(-1, 1, 1) * glm::vec3(view_at(theta_v)));
            const glm::vec3 f = shading::gltf_brdf(glm::vec3(0.8f, 0.5f, 0.2f), 0.5f, 0.4f, n, l, v);
            EXPECT_EQ(shading::gltf_sheen_over(f, glm::vec3(0.0f), 0.5f, n, l, v), f) << theta_l << " " << theta_v;
        }
    }
}

TEST(Sheen, TheTabulatedAlbedoIsTheIntegratedOne)
{
    double worst = 0.0;
    // Between the table's grid points: roughness steps of 0.025, n.v steps of 0.01.
    for (const float roughness : {0.0f, 0.0625f, 0.1875f, 0.3125f, 0.5125f, 0.7375f, 0.9125f, 1.0f}) {
        for (const double theta : {0.0, 25.3, 45.7, 60.1, 70.9, 80.3, 86.1}) {
            const double integrated = sheen_lobe_albedo(roughness, theta);
            const double tabulated = shading::gltf_sheen_albedo(roughness, float(std::cos(theta * pi / 180.0)));
            worst = std::max(worst, std::abs(tabulated - integrated));
            EXPECT_NEAR(tabulated, integrated, 0.01) << "roughness " << roughness << ", view " << theta << " degrees";
        }
    }
    std::printf("the sheen albedo's table: at most %.4f from the integral\n", worst);
}

TEST(SheenFurnace, AWhiteSurfaceUnderAWhiteSheenReflectsAtMostEverything)
{
    double most = 0.0;
    const glm::vec3 white(1.0f);
    for (const float sheen_roughness : {0.0f, 0.3f, 0.6f, 1.0f}) {
        for (const double theta : {0.0, 30.0, 60.0, 75.0, 85.0}) {
            const dvec3 albedo = directional_albedo(
                [&](glm::vec3 n, glm::vec3 l, glm::vec3 v) {
                    return shading::gltf_sheen_over(shading::gltf_brdf(white, 0.0f, 1.0f, n, l, v), white, sheen_roughness,
                                                    n, l, v);
                },
                {}, theta, lattice_17711);
            most = std::max(most, albedo.x);
            EXPECT_LE(albedo.x, 1.0 + 0.01) << "sheen roughness " << sheen_roughness << ", view " << theta;
        }
    }
    std::printf("a white glTF surface under a white sheen: albedo at most %.4f\n", most);
}

TEST(SheenFurnace, TheAmbientSplitIsTheIntegratedAlbedo)
{
    double worst = 0.0;
    const glm::vec3 white(1.0f);
    for (const float sheen_roughness : {0.0f, 0.15f, 0.3f, 0.6f, 1.0f}) {
        for (const double theta : {0.0, 30.0, 60.0, 75.0, 85.0}) {
            const dvec3 albedo = directional_albedo(
                [&](glm::vec3 n, glm::vec3 l, glm::vec3 v) {
                    return shading::gltf_sheen_over(white / float(pi), white, sheen_roughness, n, l, v);
                },
                {}, theta, lattice_17711);
            // The forward pass's ambient split: the Lambertian's albedo (1) kept by the weight, plus the sheen's.
            const float n_dot_v = float(std::cos(theta * pi / 180.0));
            const double split = shading::gltf_sheen_ambient_weight(white, sheen_roughness, n_dot_v) +
                                 shading::gltf_sheen_albedo(sheen_roughness, n_dot_v);
            worst = std::max(worst, std::abs(split - albedo.x));
            EXPECT_NEAR(split, albedo.x, 0.01) << "sheen roughness " << sheen_roughness << ", view " << theta;
        }
    }
    std::printf("a white Lambertian under a white sheen: the ambient split within %.4f of the integral\n", worst);
}

}  // namespace
}  // namespace xilight::lighting
