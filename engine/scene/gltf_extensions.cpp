#include "scene/gltf_extensions.hpp"

#include "scene/gltf_context.hpp"

#include <algorithm>
#include <array>

namespace xilight::scene::gltf {

namespace {

// Ratified Khronos extensions and the common vendor ones (the Khronos
// registry, github.com/KhronosGroup/glTF/tree/main/extensions).
constexpr std::array extensions = {
    ExtensionSupport{"KHR_lights_punctual", ""},
    ExtensionSupport{"KHR_materials_emissive_strength", ""},
    ExtensionSupport{"KHR_materials_pbrSpecularGlossiness", ""},  // converted: gltf_specular_glossiness.cpp
    ExtensionSupport{"KHR_materials_unlit", ""},  // the camera sees the base colour; the light sees a diffuse surface
    ExtensionSupport{"KHR_materials_clearcoat", ""},
    ExtensionSupport{"KHR_materials_ior", ""},
    ExtensionSupport{"KHR_materials_specular", ""},
    ExtensionSupport{"KHR_materials_sheen", ""},
    ExtensionSupport{"KHR_texture_transform", ""},
    ExtensionSupport{"KHR_mesh_quantization", ""},
    ExtensionSupport{"KHR_draco_mesh_compression", ""},  // gltf_draco.cpp
    ExtensionSupport{"EXT_meshopt_compression", ""},     // gltf_meshopt.cpp
    ExtensionSupport{"KHR_xmp_json_ld", ""},  // metadata: nothing to draw
    ExtensionSupport{"KHR_materials_transmission", "transmission: the surfaces are drawn opaque"},
    ExtensionSupport{"KHR_materials_volume", "the volume's thickness and absorption"},
    ExtensionSupport{"KHR_materials_iridescence", "iridescence"},
    ExtensionSupport{"KHR_materials_anisotropy", "anisotropy: the highlights are isotropic"},
    ExtensionSupport{"KHR_materials_dispersion", "dispersion"},
    ExtensionSupport{"KHR_materials_variants", "the material variants: the default materials are drawn"},
    ExtensionSupport{"KHR_texture_basisu", "KTX2 textures: a texture without a PNG or JPEG source is left out"},
    ExtensionSupport{"EXT_texture_webp", "WebP textures: a texture without a PNG or JPEG source is left out"},
    ExtensionSupport{"EXT_texture_avif", "AVIF textures: a texture without a PNG or JPEG source is left out"},
    ExtensionSupport{"EXT_mesh_gpu_instancing", "the instances: each mesh is drawn once, at its node"},
    ExtensionSupport{"KHR_animation_pointer", "the animations of anything but nodes' transforms and morph weights"},
    ExtensionSupport{"KHR_techniques_webgl", "the shader techniques: the materials' PBR values are drawn"},
    ExtensionSupport{"KHR_technique_webgl", "the shader techniques: the materials' PBR values are drawn"},
};

constexpr std::string_view unknown_loss = "whatever it adds to the scene";

std::string_view lost_by(std::string_view name) {
    const ExtensionSupport* known = find_extension(name);
    return known ? known->lost : unknown_loss;
}

}  // namespace

const ExtensionSupport* find_extension(std::string_view name) {
    const auto found = std::find_if(extensions.begin(), extensions.end(),
                                    [&](const ExtensionSupport& e) { return e.name == name; });
    return found == extensions.end() ? nullptr : &*found;
}

bool read_in_full(std::string_view name) { return lost_by(name).empty(); }

void check_required_extensions(const std::filesystem::path& file, const nlohmann::json& document) {
    const auto required = document.find("extensionsRequired");
    if (required == document.end() || !required->is_array()) return;  // the type is checked with the others
    for (const auto& entry : *required) {
        if (!entry.is_string()) continue;
        const std::string name = entry.get<std::string>();
        const std::string_view lost = lost_by(name);
        if (lost.empty()) continue;
        throw_scene_error(file, "requires the glTF extension " + name + " (" + std::string(lost) +
                                    "), which xilight does not read");
    }
}

void warn_of_unread_extensions(const std::vector<std::string>& used, std::vector<std::string>& warnings) {
    for (const std::string& name : used) {
        const std::string_view lost = lost_by(name);
        if (lost.empty()) continue;
        warnings.push_back("uses the glTF extension " + name + ", which xilight does not read; lost: " +
                           std::string(lost));
    }
}

}  // namespace xilight::scene::gltf
