// KHR_materials_clearcoat in brdf.glsl (gltf_clearcoat_over and the ambient
// weight), compiled as C++:
// - no coat is gltf_brdf exactly, so materials without one render as before;
// - white furnace: a white metal under a coat of any strength and roughness
//   reflects at most all of a uniform environment seen up to 60 degrees from
//   the normal. Beyond, the extension's mix (weighted by each direction's
//   Fc(v.h)) returns more than all of it, as the base specification's
//   dielectrics do (test_brdf.cpp): up to 1.35 at 85 degrees;
// - a coat over a black metal adds what a 4% dielectric's specular lobe
//   reflects; the split the forward pass uses for ambient light (the base
//   times 1 - clearcoat Fc(n.v), plus the coat's albedo) is the integrated
//   albedo within 0.015 up to 60 degrees (measured: 0.0055 at most; at 80
//   degrees it falls 0.21 short over a white metal of roughness 0.5).
#include "hemisphere_integrals.hpp"
#include "lighting/brdf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace xilight::lighting {
namespace {

using namespace test;

// The coat over glTF's BRDF, as the forward pass layers it.
glm::vec3 coated_brdf(glm::vec3 base, float metallic, float roughness, float clearcoat, float coat_roughness, glm::vec3 n,
                      glm::vec3 l, glm::vec3 v)
{
    return shading::gltf_clearcoat_over(shading::gltf_brdf(base, metallic, roughness, n, l, v), clearcoat, coat_roughness,
                                        n, l, v);
}

dvec3 coated_albedo(glm::vec3 base, float metallic, float roughness, float clearcoat, float coat_roughness, double theta)
{
    return directional_albedo(
        [&](glm::vec3 n, glm::vec3 l, glm::vec3 v) {
            return coated_brdf(base, metallic, roughness, clearcoat, coat_roughness, n, l, v);
        },
        {reference_alpha(roughness), reference_alpha(coat_roughness)}, theta);
}

TEST(Clearcoat, NoCoatIsTheBaseBrdfExactly)
{
    const glm::vec3 n(0, 0, 1);
    for (const double theta_l : {0.0, 30.0, 60.0, 89.0}) {
        for (const double theta_v : {0.0, 45.0, 80.0}) {
            const glm::vec3 l(view_at(theta_l)), v(glm::vec3(-1, 1, 1) * glm::vec3(view_at(theta_v)));
            for (const float roughness : {0.0f, 0.3f, 1.0f}) {
                const glm::vec3 base = shading::gltf_brdf(glm::vec3(0.8f, 0.5f, 0.2f), 0.5f, roughness, n, l, v);
                const glm::vec3 coated =
                    coated_brdf(glm::vec3(0.8f, 0.5f, 0.2f), 0.5f, roughness, 0.0f, 0.2f, n, l, v);
                EXPECT_EQ(base, coated) << theta_l << " " << theta_v << " " << roughness;
            }
        }
    }
}

TEST(ClearcoatFurnace, AWhiteMetalUnderACoatReflectsAtMostEverything)
{
    double most = 0.0, most_grazing = 0.0;
    for (const float clearcoat : {0.5f, 1.0f}) {
        for (const float coat_roughness : {0.05f, 0.3f, 1.0f}) {
            for (const float roughness : {0.1f, 0.5f, 1.0f}) {
                for (const double theta : {0.0, 30.0, 45.0, 60.0}) {
                    const double albedo = coated_albedo(glm::vec3(1.0f), 1.0f, roughness, clearcoat, coat_roughness, theta).x;
                    EXPECT_LE(albedo, 1.01) << clearcoat << " " << coat_roughness << " " << roughness << " " << theta;
                    most = std::max(most, albedo);
                }
                most_grazing = std::max(most_grazing, coated_albedo(glm::vec3(1.0f), 1.0f, roughness, clearcoat, coat_roughness, 85.0).x);
            }
        }
    }
    std::printf("coated white metal: largest albedo %.4f up to 60 degrees, %.4f at 85 degrees\n", most, most_grazing);
}

TEST(Clearcoat, TheAmbientSplitMatchesTheIntegratedAlbedo)
{
    double worst = 0.0, worst_grazing = 0.0;
    for (const float coat_roughness : {0.05f, 0.3f, 1.0f}) {
        {
            const float n_dot_v = float(std::cos(80.0 * pi / 180.0));
            const double white = coated_albedo(glm::vec3(1.0f), 1.0f, 0.5f, 1.0f, coat_roughness, 80.0).x;
            const double white_base = coated_albedo(glm::vec3(1.0f), 1.0f, 0.5f, 0.0f, coat_roughness, 80.0).x;
            const double coat = shading::gltf_ambient_specular(glm::vec3(0.04f), coat_roughness, n_dot_v).x;
            worst_grazing = std::max(worst_grazing,
                                     std::abs(white - shading::gltf_clearcoat_ambient_weight(1.0f, n_dot_v) * white_base - coat));
        }
        for (const double theta : {0.0, 30.0, 45.0, 60.0}) {
            SCOPED_TRACE(testing::Message() << "coat roughness " << coat_roughness << ", view at " << theta);
            const float n_dot_v = float(std::cos(theta * pi / 180.0));
            const double coat = shading::gltf_ambient_specular(glm::vec3(0.04f), coat_roughness, n_dot_v).x;
            // Over a black metal (f0 = 0: its own lobe is only the Schlick tail) the coat is nearly all there is.
            const double black = coated_albedo(glm::vec3(0.0f), 1.0f, 0.5f, 1.0f, coat_roughness, theta).x;
            const double black_base = coated_albedo(glm::vec3(0.0f), 1.0f, 0.5f, 0.0f, coat_roughness, theta).x;
            const float weight = shading::gltf_clearcoat_ambient_weight(1.0f, n_dot_v);
            EXPECT_NEAR(black, weight * black_base + coat, 0.015);
            const double white = coated_albedo(glm::vec3(1.0f), 1.0f, 0.5f, 1.0f, coat_roughness, theta).x;
            const double white_base = coated_albedo(glm::vec3(1.0f), 1.0f, 0.5f, 0.0f, coat_roughness, theta).x;
            EXPECT_NEAR(white, weight * white_base + coat, 0.015);
            worst = std::max({worst, std::abs(black - weight * black_base - coat), std::abs(white - weight * white_base - coat)});
            if (theta == 0.0 && coat_roughness <= 0.3f) {
                EXPECT_NEAR(black - black_base, 0.04, 0.01) << "a 4% coat";
            }
        }
    }
    std::printf("ambient split: largest error %.4f up to 60 degrees; %.4f at 80 degrees over a white metal of roughness 0.5\n",
                worst, worst_grazing);
}

}  // namespace
}  // namespace xilight::lighting
