// Internal to the glTF loader: KHR_materials_pbrSpecularGlossiness read from
// a material and turned into metallic-roughness (scene/specular_glossiness.hpp).
// A material of factors only is converted where it is read. One with textures
// is converted texel by texel once its images are decoded: until then its
// base-colour and metallic-roughness slots hold the diffuse and
// specular-glossiness textures, so that convert_images decodes them.
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/scene.hpp"
#include "scene/specular_glossiness.hpp"

#include <optional>
#include <string>
#include <vector>

namespace xilight::scene::gltf {

inline constexpr const char* specular_glossiness_extension = "KHR_materials_pbrSpecularGlossiness";

struct SpecularGlossinessMaterial {
    std::uint32_t material = 0;  // index into Scene::materials
    std::string name;            // "material 0 'box'", for messages
    SpecularGlossiness factors;
    TextureRef diffuse, specular_glossiness;
    bool textured() const { return diffuse.present() || specular_glossiness.present(); }
};

// Material `index`'s extension, or none. Throws for factors outside [0, 1].
std::optional<SpecularGlossinessMaterial> read_specular_glossiness(const LoadContext& context, int index,
                                                                   const std::string& name);

// Sets `material` from the extension: converted factors, and for a textured
// one the source textures in its base-colour and metallic-roughness slots.
void apply_factors(const SpecularGlossinessMaterial& source, Material& material);

// Bakes each textured material's converted base colour and metallic-roughness
// into new images and textures of `scene` (on the diffuse texture's texels and
// mapping), and points the material at them.
void bake_specular_glossiness_textures(const LoadContext& context, const std::vector<SpecularGlossinessMaterial>& sources,
                                       Scene& scene);

}  // namespace xilight::scene::gltf
