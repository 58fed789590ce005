#include "scene/specular_glossiness.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::scene {
namespace {

constexpr float dielectric_f0 = 0.04f;  // glTF's metallic-roughness dielectrics reflect 4% at normal incidence
constexpr float tiny = 1e-6f;

// The brightness the conversion compares colours by (ITU-R BT.601 weights on
// squared channels).
float brightness(glm::vec3 c) { return std::sqrt(0.299f * c.r * c.r + 0.587f * c.g * c.g + 0.114f * c.b * c.b); }

// The metalness m at which a metallic-roughness surface's diffuse and
// specular brightness match the given ones: the root in [0, 1] of
// a m^2 + b m + c = 0, from F0 = lerp(0.04, base, m) and
// diffuse = base (1 - 0.04) (1 - m) / (1 - max specular).
float solve_metallic(float diffuse, float specular, float one_minus_specular_strength) {
    if (specular < dielectric_f0) return 0.0f;
    const float a = dielectric_f0;
    const float b = diffuse * one_minus_specular_strength / (1.0f - dielectric_f0) + specular - 2.0f * dielectric_f0;
    const float c = dielectric_f0 - specular;
    const float discriminant = std::max(b * b - 4.0f * a * c, 0.0f);
    return std::clamp((-b + std::sqrt(discriminant)) / (2.0f * a), 0.0f, 1.0f);
}

}  // namespace

MetallicRoughness to_metallic_roughness(const SpecularGlossiness& m) {
    const float one_minus_specular_strength = 1.0f - std::max({m.specular.r, m.specular.g, m.specular.b});
    const float metallic = solve_metallic(brightness(m.diffuse), brightness(m.specular), one_minus_specular_strength);
    const glm::vec3 from_diffuse =
        m.diffuse * (one_minus_specular_strength / (1.0f - dielectric_f0) / std::max(1.0f - metallic, tiny));
    const glm::vec3 from_specular = (m.specular - glm::vec3(dielectric_f0 * (1.0f - metallic))) / std::max(metallic, tiny);
    const glm::vec3 base = glm::mix(from_diffuse, from_specular, metallic * metallic);
    return {glm::clamp(base, 0.0f, 1.0f), m.alpha, metallic, std::clamp(1.0f - m.glossiness, 0.0f, 1.0f)};
}

}  // namespace xilight::scene
