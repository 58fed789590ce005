#include "scene/gltf_material.hpp"

#include "scene/gltf_extension_values.hpp"
#include "scene/gltf_specular_glossiness.hpp"
#include "scene/gltf_textures.hpp"

#include <cmath>
#include <string>

namespace xilight::scene::gltf {

namespace {

constexpr const char* emissive_strength_extension = "KHR_materials_emissive_strength";
constexpr const char* unlit_extension = "KHR_materials_unlit";
constexpr const char* clearcoat_extension = "KHR_materials_clearcoat";
constexpr const char* sheen_extension = "KHR_materials_sheen";
constexpr const char* ior_extension = "KHR_materials_ior";
constexpr const char* specular_extension = "KHR_materials_specular";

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

// extension[key], a texture info, as a reference named "NAME KEY" in messages.
TextureRef extension_texture(const LoadContext& context, const tinygltf::Value& extension, const char* key,
                             const std::string& name) {
    return texture_ref(context, texture_info(extension, key), name + " " + key);
}

// KHR_materials_clearcoat's factors, its strength (R) and roughness (G)
// textures and its normal texture with its scale into `material`.
void read_clearcoat(const LoadContext& context, const tinygltf::Material& source, const std::string& name,
                    Material& material) {
    const auto found = source.extensions.find(clearcoat_extension);
    if (found == source.extensions.end()) return;
    const tinygltf::Value& extension = found->second;  // an object: gltf_schema.cpp checks the types
    material.clearcoat = unit_factor(context, extension, clearcoat_extension, "clearcoatFactor", 0.0f, name);
    material.clearcoat_roughness = unit_factor(context, extension, clearcoat_extension, "clearcoatRoughnessFactor", 0.0f, name);
    material.clearcoat_texture = extension_texture(context, extension, "clearcoatTexture", name);
    material.clearcoat_roughness_texture = extension_texture(context, extension, "clearcoatRoughnessTexture", name);
    material.clearcoat_normal_texture = extension_texture(context, extension, "clearcoatNormalTexture", name);
    if (extension.Has("clearcoatNormalTexture") && extension.Get("clearcoatNormalTexture").Has("scale")) {
        const double scale = extension.Get("clearcoatNormalTexture").Get("scale").GetNumberAsDouble();
        if (!(std::abs(scale) <= max_scene_value)) {
            context.fail(name + ": " + clearcoat_extension + ".clearcoatNormalTexture.scale must be a finite number");
        }
        material.clearcoat_normal_scale = float(scale);
    }
}

// KHR_materials_sheen's factors and textures (colour in RGB, roughness in A) into `material`.
void read_sheen(const LoadContext& context, const tinygltf::Material& source, const std::string& name,
                Material& material) {
    const auto found = source.extensions.find(sheen_extension);
    if (found == source.extensions.end()) return;
    const tinygltf::Value& extension = found->second;  // the types are checked in gltf_schema.cpp
    for (int c = 0; c < 3; ++c) {
        material.sheen_color[c] = unit_factor(context, extension, sheen_extension, "sheenColorFactor", 0.0f, name, c);
    }
    material.sheen_roughness = unit_factor(context, extension, sheen_extension, "sheenRoughnessFactor", 0.0f, name);
    material.sheen_color_texture = extension_texture(context, extension, "sheenColorTexture", name);
    material.sheen_roughness_texture = extension_texture(context, extension, "sheenRoughnessTexture", name);
}

// KHR_materials_ior's ior (at least 1; the extension's 0, a perfect
// reflector, is refused) and KHR_materials_specular's factors and textures
// (strength in A, colour in RGB).
void read_ior_and_specular(const LoadContext& context, const tinygltf::Material& source, const std::string& name,
                           Material& material) {
    if (const auto ior = source.extensions.find(ior_extension); ior != source.extensions.end() && ior->second.Has("ior")) {
        const double value = ior->second.Get("ior").GetNumberAsDouble();
        if (!(value >= 1.0 && value <= 10.0)) context.fail(name + ": " + ior_extension + ".ior must be a number from 1 to 10");
        material.ior = float(value);
    }
    const auto found = source.extensions.find(specular_extension);
    if (found == source.extensions.end()) return;
    const tinygltf::Value& extension = found->second;  // the types are checked in gltf_schema.cpp
    material.specular = unit_factor(context, extension, specular_extension, "specularFactor", 1.0f, name);
    if (extension.Has("specularColorFactor")) {
        for (int c = 0; c < 3; ++c) {
            const double value = extension.Get("specularColorFactor").Get(c).GetNumberAsDouble();
            if (!(value >= 0.0 && value <= max_scene_value)) {
                context.fail(name + ": " + specular_extension + ".specularColorFactor must be numbers of at least 0");
            }
            material.specular_color[c] = float(value);
        }
    }
    material.specular_texture = extension_texture(context, extension, "specularTexture", name);
    material.specular_color_texture = extension_texture(context, extension, "specularColorTexture", name);
}

AlphaMode alpha_mode(const LoadContext& context, const tinygltf::Material& material, const std::string& name) {
    if (material.alphaMode == "OPAQUE") return AlphaMode::opaque;
    if (material.alphaMode == "MASK") return AlphaMode::mask;
    if (material.alphaMode == "BLEND") return AlphaMode::blend;
    context.fail(name + ": alphaMode '" + material.alphaMode + "' is not OPAQUE, MASK or BLEND");
}

Material convert(const LoadContext& context, int index, std::vector<SpecularGlossinessMaterial>& specular_glossiness) {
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
    material.alpha = float(pbr.baseColorFactor[3]);
    material.alpha_mode = alpha_mode(context, source, name);
    if (!(source.alphaCutoff >= 0.0)) context.fail(name + ": alphaCutoff must be a number of at least 0");
    material.alpha_cutoff = float(source.alphaCutoff);
    if (!std::isfinite(source.normalTexture.scale)) context.fail(name + ": normalTexture.scale is not finite");
    material.normal_scale = float(source.normalTexture.scale);
    if (!in_unit_range(source.occlusionTexture.strength)) {
        context.fail(name + ": occlusionTexture.strength is outside [0, 1]");
    }
    material.occlusion_strength = float(source.occlusionTexture.strength);
    material.base_color_texture = texture_ref(context, pbr.baseColorTexture, name + " baseColorTexture");
    material.metallic_roughness_texture =
        texture_ref(context, pbr.metallicRoughnessTexture, name + " metallicRoughnessTexture");
    material.normal_texture = texture_ref(context, source.normalTexture, name + " normalTexture");
    material.occlusion_texture = texture_ref(context, source.occlusionTexture, name + " occlusionTexture");
    material.emissive_texture = texture_ref(context, source.emissiveTexture, name + " emissiveTexture");
    material.unlit = source.extensions.count(unlit_extension) > 0;  // an object: gltf_schema.cpp checks it
    read_clearcoat(context, source, name, material);
    read_sheen(context, source, name, material);
    read_ior_and_specular(context, source, name, material);
    if (auto converted = read_specular_glossiness(context, index, name)) {
        apply_factors(*converted, material);
        specular_glossiness.push_back(std::move(*converted));
    }
    return material;
}

}  // namespace

std::vector<Material> convert_materials(const LoadContext& context, std::vector<SpecularGlossinessMaterial>& specular_glossiness) {
    std::vector<Material> materials;
    for (std::size_t i = 0; i < context.model.materials.size(); ++i) {
        materials.push_back(convert(context, int(i), specular_glossiness));
    }
    return materials;
}

Material default_material() {
    Material material;
    material.name = "default";
    return material;
}

}  // namespace xilight::scene::gltf
