// default_ambient_irradiance and its pieces on hand-built scenes whose
// answers follow from the formula by hand.
#include "lighting/ambient.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace xilight::lighting {
namespace {

using scene::Light;
using scene::LightType;
using scene::Material;
using scene::Primitive;
using scene::Scene;

constexpr float pi = glm::pi<float>();

// One quad (two triangles) a, b, c, d with the given material.
Primitive quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, std::uint32_t material)
{
    Primitive primitive;
    for (const glm::vec3& corner : {a, b, c, d})
        primitive.vertices.push_back({corner, glm::vec3(0.0f, 0.0f, 1.0f)});
    primitive.indices = {0, 1, 2, 0, 2, 3};
    primitive.material = material;
    return primitive;
}

// The closed unit cube [0, 1]³, its floor in material floor_material and the
// other five faces in material 0. Area 6.
Scene unit_cube(std::uint32_t floor_material = 0)
{
    Scene scene;
    scene.primitives = {
        quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, floor_material),  // floor y = 0
        quad({0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}, 0),               // ceiling y = 1
        quad({0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}, 0),               // x = 0
        quad({1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}, 0),               // x = 1
        quad({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, 0),               // z = 0
        quad({0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, 0)};              // z = 1
    scene.bounds = {glm::vec3(0.0f), glm::vec3(1.0f)};
    return scene;
}

Material diffuse(glm::vec3 albedo)
{
    Material material;
    material.base_color = albedo;
    return material;
}

Material emitter(glm::vec3 radiance)
{
    Material material;
    material.base_color = glm::vec3(0.8f);  // ignored: emitters are not counted as reflectors
    material.emission = radiance;
    return material;
}

void expect_vec_near(glm::vec3 actual, glm::vec3 expected, float relative)
{
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], relative * std::abs(expected[i])) << "channel " << i;
}

// A 0.5 x 0.5 light just under the ceiling, emitting down: area 0.25.
Scene cube_with_ceiling_light(glm::vec3 albedo, glm::vec3 radiance)
{
    Scene scene = unit_cube();
    scene.materials = {diffuse(albedo), emitter(radiance)};
    scene.primitives.push_back(
        quad({0.25f, 0.99f, 0.25f}, {0.75f, 0.99f, 0.25f}, {0.75f, 0.99f, 0.75f}, {0.25f, 0.99f, 0.75f}, 1));
    Light light;
    light.type = LightType::area;
    light.color = radiance;
    scene.lights = {light};  // the same emitter: must not be counted twice
    return scene;
}

TEST(DefaultAmbient, ClosedCubeWithAreaLightMatchesFormula)
{
    const glm::vec3 albedo(0.5f, 0.25f, 0.75f);
    const glm::vec3 radiance(1.0f, 2.0f, 3.0f);
    const Scene scene = cube_with_ceiling_light(albedo, radiance);

    const glm::vec3 power = pi * radiance * 0.25f;  // Φ = π L A_emitter
    expect_vec_near(emitted_power(scene), power, 1e-6f);
    expect_vec_near(mean_reflectance(scene), albedo, 1e-6f);
    EXPECT_NEAR(surface_area(scene), 6.0f, 1e-6f);
    // E = Φ ρ / (A (1 - ρ)), channel by channel:
    const glm::vec3 by_hand(pi * 0.25f * 1.0f * 0.5f / (6.0f * 0.5f), pi * 0.25f * 2.0f * 0.25f / (6.0f * 0.75f),
                            pi * 0.25f * 3.0f * 0.75f / (6.0f * 0.25f));
    expect_vec_near(default_ambient_irradiance(scene), by_hand, 1e-6f);
}

TEST(DefaultAmbient, MeanReflectanceIsAreaWeighted)
{
    Scene scene = unit_cube(1);
    scene.materials = {diffuse(glm::vec3(0.6f)), diffuse(glm::vec3(0.0f, 0.3f, 0.6f))};
    // Five faces of 0.6 and a floor of (0, 0.3, 0.6), each face area 1.
    expect_vec_near(mean_reflectance(scene), glm::vec3(3.0f / 6.0f, 3.3f / 6.0f, 0.6f), 1e-6f);
}

TEST(DefaultAmbient, PointLightPowerIsFourPiIntensity)
{
    Scene scene = unit_cube();
    scene.materials = {diffuse(glm::vec3(0.5f))};
    Light light;
    light.type = LightType::point;
    light.position = glm::vec3(0.5f);
    light.color = glm::vec3(2.0f, 1.0f, 0.5f);
    scene.lights = {light};

    const glm::vec3 power = 4.0f * pi * light.color;
    expect_vec_near(emitted_power(scene), power, 1e-6f);
    expect_vec_near(default_ambient_irradiance(scene), power * 0.5f / (6.0f * 0.5f), 1e-6f);

    scene.lights[0].type = LightType::spot;  // counted like the point light it masks
    expect_vec_near(emitted_power(scene), power, 1e-6f);
}

TEST(DefaultAmbient, DirectionalLightPowerIsIrradianceTimesProjectedBounds)
{
    Scene scene = unit_cube();
    scene.materials = {diffuse(glm::vec3(0.5f))};
    scene.bounds = {glm::vec3(0.0f), glm::vec3(2.0f, 3.0f, 4.0f)};
    Light light;
    light.type = LightType::directional;
    light.color = glm::vec3(10.0f);
    light.direction = glm::vec3(0.0f, -1.0f, 0.0f);  // straight down: the 2 x 4 top face
    scene.lights = {light};
    expect_vec_near(emitted_power(scene), glm::vec3(80.0f), 1e-6f);

    scene.lights[0].direction = glm::vec3(-1.0f, -1.0f, -1.0f);  // not unit on purpose
    const float diagonal = (3.0f * 4.0f + 2.0f * 4.0f + 2.0f * 3.0f) / std::sqrt(3.0f);
    expect_vec_near(emitted_power(scene), glm::vec3(10.0f * diagonal), 1e-6f);
}

TEST(DefaultAmbient, ReflectanceOfOneIsClamped)
{
    const Scene scene = cube_with_ceiling_light(glm::vec3(1.0f, 0.995f, 0.5f), glm::vec3(1.0f));
    const float power = pi * 0.25f;
    const glm::vec3 ambient = default_ambient_irradiance(scene);
    EXPECT_TRUE(std::isfinite(ambient.x) && std::isfinite(ambient.y));
    EXPECT_NEAR(ambient.x, power * 0.99f / (6.0f * 0.01f), 1e-4f * ambient.x);
    EXPECT_NEAR(ambient.y, ambient.x, 1e-6f * ambient.x);  // 0.995 clamps to the same 0.99
    EXPECT_NEAR(ambient.z, power * 0.5f / (6.0f * 0.5f), 1e-6f);
}

TEST(DefaultAmbient, NoReflectingSurfaceGivesZero)
{
    Scene scene;
    scene.materials = {emitter(glm::vec3(5.0f))};
    scene.primitives = {quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, 0)};
    EXPECT_EQ(surface_area(scene), 0.0f);
    EXPECT_EQ(mean_reflectance(scene), glm::vec3(0.0f));
    EXPECT_EQ(default_ambient_irradiance(scene), glm::vec3(0.0f));
}

TEST(DefaultAmbient, NoLightGivesZero)
{
    Scene scene = unit_cube();
    scene.materials = {diffuse(glm::vec3(0.5f))};
    EXPECT_EQ(default_ambient_irradiance(scene), glm::vec3(0.0f));
}

}  // namespace
}  // namespace xilight::lighting
