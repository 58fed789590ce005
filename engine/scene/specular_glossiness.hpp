// KHR_materials_pbrSpecularGlossiness, converted to metallic-roughness as
// the Khronos converters do (glTF-Transform's and the Sample Viewer's
// "specular-glossiness to metallic-roughness"): the metalness that makes the
// diffuse and specular colours' brightnesses agree with a dielectric's 4%
// reflectance, the base colour blended between what the diffuse colour and
// what the specular colour imply, and roughness = 1 - glossiness.
#pragma once

#include <glm/glm.hpp>

namespace xilight::scene {

struct SpecularGlossiness {
    glm::vec3 diffuse{1.0f};   // linear
    float alpha = 1.0f;
    glm::vec3 specular{1.0f};  // linear F0
    float glossiness = 1.0f;
};

struct MetallicRoughness {
    glm::vec3 base_color{1.0f};  // linear, in [0, 1]
    float alpha = 1.0f;
    float metallic = 0.0f;
    float roughness = 1.0f;
};

MetallicRoughness to_metallic_roughness(const SpecularGlossiness& material);

}  // namespace xilight::scene
