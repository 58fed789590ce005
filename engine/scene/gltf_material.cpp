#include "scene/gltf_material.hpp"

#include <cmath>
#include <string>

namespace xilight::scene::gltf {

namespace {

constexpr const char* emissive_strength_extension = "KHR_materials_emissive_strength";

bool in_unit_range(double v) { return v >= 0.0 && v <= 1.0; }  // false for NaN

float emissive_strength(const LoadContext& context, const tinygltf::Material& material, const std::string& name) {
    const auto found = material.extensions.find(emissive_strength_extension);
    if (found == material.extensions.end()) return 1.0f;
    const tinygltf::Value& extension = found->second;
    if (!extension.IsObject()) context.fail(name + ": " + emissive_strength_extension + " is not an object");
    if (!extension.Has("emissiveStrength")) return 1.0f;  // the extension's default
    const tinygltf::Value& strength = extension.Get("emissiveStrength");
    const double value = strength.IsNumber() ? strength.GetNumberAsDouble() : -1.0;
    if (!(value >= 0.0 && value <= max_scene_value)) {
        context.fail(name + ": " + emissive_strength_extension + ".emissiveStrength must be a number from 0 to 1e18");
    }
    return float(value);
}

bool uses_textures(const tinygltf::Material& material) {
    return material.pbrMetallicRoughness.baseColorTexture.index >= 0 ||
           material.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0 ||
           material.normalTexture.index >= 0 || material.occlusionTexture.index >= 0 ||
           material.emissiveTexture.index >= 0;
}

Material convert(const LoadContext& context, int index) {
    const tinygltf::Material& source = context.model.materials[std::size_t(index)];
    const std::string name = describe("material", index, source.name);
    const auto& pbr = source.pbrMetallicRoughness;

    for (std::size_t c = 0; c < 3; ++c) {
        if (!in_unit_range(source.emissiveFactor[c])) context.fail(name + ": emissiveFactor is outside [0, 1]");
    }
    for (std::size_t c = 0; c < 4; ++c) {
        if (!in_unit_range(pbr.baseColorFactor[c])) context.fail(name + ": baseColorFactor is outside [0, 1]");
    }
    if (!in_unit_range(pbr.metallicFactor)) context.fail(name + ": metallicFactor is outside [0, 1]");
    if (!in_unit_range(pbr.roughnessFactor)) context.fail(name + ": roughnessFactor is outside [0, 1]");

    Material material;
    material.name = source.name;
    material.base_color = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
    material.emission = glm::vec3(source.emissiveFactor[0], source.emissiveFactor[1], source.emissiveFactor[2]) *
                        emissive_strength(context, source, name);
    material.metallic = float(pbr.metallicFactor);
    material.roughness = float(pbr.roughnessFactor);
    material.double_sided = source.doubleSided;
    return material;
}

}  // namespace

std::vector<Material> convert_materials(const LoadContext& context) {
    std::vector<Material> materials;
    std::size_t textured = 0, translucent = 0;
    for (std::size_t i = 0; i < context.model.materials.size(); ++i) {
        materials.push_back(convert(context, int(i)));
        if (uses_textures(context.model.materials[i])) ++textured;
        if (context.model.materials[i].alphaMode != "OPAQUE") ++translucent;
    }
    if (textured > 0) {
        context.warn("textures are ignored (" + std::to_string(textured) +
                     " materials use them); only the material factors are read");
    }
    if (translucent > 0) {
        context.warn("alphaMode MASK and BLEND are ignored (" + std::to_string(translucent) +
                     " materials use them); every surface is opaque");
    }
    return materials;
}

Material default_material() {
    Material material;
    material.name = "default";
    return material;
}

}  // namespace xilight::scene::gltf
