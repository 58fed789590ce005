// The default of the constant ambient term (thesis eq. 3.13, i_a = l_a k_a),
// derived from the scene's power and materials instead of a magic number.
#pragma once

#include "scene/scene.hpp"

#include <glm/glm.hpp>

namespace xilight::lighting {

// Radiant power per RGB channel (W) that the scene's lights emit:
// - emissive triangles (one-sided Lambertian emitters): Φ = π L_e area each;
// - point lights: 4π I (isotropic);
// - spot lights: 4π I as well, i.e. the power of the point light the cone
//   masks; this overestimates what leaves the cone, 2π (1 - cos outer) I;
// - directional lights: irradiance times the projected area of the scene's
//   bounding box seen along the light, i.e. all light that reaches the box;
// - area lights are not counted again: their emitter is the scene's emissive
//   triangles, already counted above.
glm::vec3 emitted_power(const scene::Scene& scene);

// Area-weighted mean reflectance (materials' base_color) over all
// non-emissive triangles, per RGB channel; 0 when there are none.
glm::vec3 mean_reflectance(const scene::Scene& scene);

// Total area of the non-emissive triangles.
float surface_area(const scene::Scene& scene);

// The classic radiosity ambient estimate (Cohen et al. 1988, "A progressive
// refinement approach to fast radiosity image generation"): if the emitted
// power Φ spreads evenly over the area A of surfaces of mean reflectance ρ̄,
// interreflection adds on average
//   E_ambient = Φ ρ̄ / (A (1 - ρ̄))   (the geometric series ρ̄ + ρ̄² + ...)
// of irradiance, per channel. Exact for a closed room of uniform ρ with every
// surface seeing the same light; it overestimates for open scenes (the Cornell
// box's missing front wall lets light escape). 0 when A = 0.
glm::vec3 default_ambient_irradiance(const scene::Scene& scene);

}  // namespace xilight::lighting
