// Internal to the glTF loader: glTF metallic-roughness materials, their
// factors, alpha mode and texture references.
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/gltf_specular_glossiness.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace xilight::scene::gltf {

// The file's materials in file order, so glTF material indices stay valid.
// Emission is emissiveFactor * KHR_materials_emissive_strength. Values outside
// the ranges the glTF spec allows throw. Materials with
// KHR_materials_pbrSpecularGlossiness are converted from its factors and
// listed in `specular_glossiness`, for bake_specular_glossiness_textures.
std::vector<Material> convert_materials(const LoadContext& context,
                                        std::vector<SpecularGlossinessMaterial>& specular_glossiness);

// Used by primitives that name no material.
Material default_material();

}  // namespace xilight::scene::gltf
