// material_block (render/material_set.hpp): what a material's uniform block
// holds for shaders/material.glsl, on the CPU.
#include "render/material_set.hpp"

#include <gtest/gtest.h>

namespace xilight::render {
namespace {

TEST(MaterialBlock, DielectricF0ReachesTheShaderUnclampedForTheColourTextureToMultiply) {
    // KHR_materials_specular: min(F0(ior) * specularColorFactor * texture, 1), clamped last.
    scene::Material m;
    m.ior = 3.0f;                    // ((3 - 1) / (3 + 1))^2 = 0.25
    m.specular_color = {8.0f, 2.0f, 0.5f};
    m.specular_color_texture = {.texture = 0};
    const MaterialBlock block = material_block(m);
    EXPECT_EQ(glm::vec3(block.specular), glm::vec3(2.0f, 0.5f, 0.125f)) << "a texel of 0.25 must still give 0.5";
    EXPECT_EQ(m.dielectric_f0(), glm::vec3(1.0f, 0.5f, 0.125f));
    EXPECT_EQ(glm::vec3(material_block(scene::Material{}).specular), glm::vec3(0.04f)) << "glTF's default";
}

}  // namespace
}  // namespace xilight::render
