// Internal to the glTF loader: glTF materials as the renderer's Lambertian ones.
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace xilight::scene::gltf {

// The file's materials in file order, so glTF material indices stay valid.
// Emission is emissiveFactor * KHR_materials_emissive_strength. Values outside
// the ranges the glTF spec allows throw; textures are ignored with a warning.
std::vector<Material> convert_materials(const LoadContext& context);

// Used by primitives that name no material.
Material default_material();

}  // namespace xilight::scene::gltf
