#include "scene/gltf_specular_glossiness.hpp"

#include "image/image_io.hpp"
#include "scene/gltf_extension_values.hpp"
#include "scene/gltf_textures.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::scene::gltf {
namespace {

// The factor `key` of `n` numbers in [0, 1], 1 where the file gives none.
template <int n>
glm::vec<n, float> factor(const LoadContext& context, const tinygltf::Value& extension, const char* key,
                          const std::string& name) {
    glm::vec<n, float> value(1.0f);
    for (int i = 0; i < n; ++i) value[i] = unit_factor(context, extension, specular_glossiness_extension, key, 1.0f, name, i);
    return value;
}

bool same_mapping(const TextureRef& a, const TextureRef& b) { return a.texcoord == b.texcoord && a.transform == b.transform; }

// The texel of `image` nearest to (u, v) in [0, 1]^2, as four bytes.
const std::uint8_t* texel(const Image& image, float u, float v) {
    const auto x = std::min(image.width - 1, std::uint32_t(u * float(image.width)));
    const auto y = std::min(image.height - 1, std::uint32_t(v * float(image.height)));
    return &image.rgba[4 * (std::size_t(y) * image.width + x)];
}

std::uint8_t byte(float unit) { return std::uint8_t(std::lround(std::clamp(unit, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

std::optional<SpecularGlossinessMaterial> read_specular_glossiness(const LoadContext& context, int index,
                                                                   const std::string& name) {
    const tinygltf::Material& source = context.model.materials[std::size_t(index)];
    const auto found = source.extensions.find(specular_glossiness_extension);
    if (found == source.extensions.end()) return std::nullopt;
    const tinygltf::Value& extension = found->second;
    SpecularGlossinessMaterial material;
    material.material = std::uint32_t(index);
    material.name = name;
    const glm::vec4 diffuse = factor<4>(context, extension, "diffuseFactor", name);
    material.factors.diffuse = glm::vec3(diffuse);
    material.factors.alpha = diffuse.a;
    material.factors.specular = factor<3>(context, extension, "specularFactor", name);
    material.factors.glossiness = unit_factor(context, extension, specular_glossiness_extension, "glossinessFactor", 1.0f, name);
    const std::string where = name + " " + specular_glossiness_extension;
    material.diffuse = texture_ref(context, texture_info(extension, "diffuseTexture"), where + ".diffuseTexture");
    material.specular_glossiness = texture_ref(context, texture_info(extension, "specularGlossinessTexture"),
                                               where + ".specularGlossinessTexture");
    return material;
}

void apply_factors(const SpecularGlossinessMaterial& source, Material& material) {
    const MetallicRoughness converted = to_metallic_roughness(source.factors);
    material.base_color = converted.base_color;
    material.alpha = converted.alpha;
    material.metallic = converted.metallic;
    material.roughness = converted.roughness;
    // The file's metallic-roughness textures are its fallback for viewers without the extension.
    material.base_color_texture = source.diffuse;
    material.metallic_roughness_texture = source.specular_glossiness;
}

void bake_specular_glossiness_textures(const LoadContext& context, const std::vector<SpecularGlossinessMaterial>& sources,
                                       Scene& scene) {
    for (const SpecularGlossinessMaterial& source : sources) {
        if (!source.textured()) continue;
        auto image_of = [&](const TextureRef& ref) -> const Image* {
            return ref.present() ? &scene.images[scene.textures[std::size_t(ref.texture)].image] : nullptr;
        };
        const Image* diffuse = image_of(source.diffuse);
        const Image* specular = image_of(source.specular_glossiness);
        if (diffuse && specular && !same_mapping(source.diffuse, source.specular_glossiness)) {
            context.warn(source.name + ": its specularGlossinessTexture maps differently from its diffuseTexture; "
                         "converted on the diffuse texture's mapping");
        }
        const Image& shape = diffuse ? *diffuse : *specular;
        const TextureRef& mapping = diffuse ? source.diffuse : source.specular_glossiness;
        Image base{.name = source.name + " base colour (converted from " + specular_glossiness_extension + ")",
                   .width = shape.width, .height = shape.height};
        Image metallic_roughness{.name = source.name + " metallic-roughness (converted)", .width = shape.width,
                                 .height = shape.height};
        base.rgba.resize(shape.rgba.size());
        metallic_roughness.rgba.resize(shape.rgba.size());
        glm::dvec3 sum(0.0);
        for (std::uint32_t y = 0; y < shape.height; ++y) {
            for (std::uint32_t x = 0; x < shape.width; ++x) {
                const float u = (float(x) + 0.5f) / float(shape.width), v = (float(y) + 0.5f) / float(shape.height);
                SpecularGlossiness texel_material = source.factors;
                if (diffuse) {
                    const std::uint8_t* d = texel(*diffuse, u, v);
                    texel_material.diffuse *= glm::vec3(image::srgb_decode(d[0]), image::srgb_decode(d[1]), image::srgb_decode(d[2]));
                    texel_material.alpha *= float(d[3]) / 255.0f;
                }
                if (specular) {
                    const std::uint8_t* s = texel(*specular, u, v);
                    texel_material.specular *= glm::vec3(image::srgb_decode(s[0]), image::srgb_decode(s[1]), image::srgb_decode(s[2]));
                    texel_material.glossiness *= float(s[3]) / 255.0f;
                }
                const MetallicRoughness converted = to_metallic_roughness(texel_material);
                const std::size_t at = 4 * (std::size_t(y) * shape.width + x);
                for (int c = 0; c < 3; ++c) base.rgba[at + c] = byte(image::srgb_encode(converted.base_color[c]));
                base.rgba[at + 3] = byte(converted.alpha);
                // glTF's metallic-roughness texture: roughness in G, metalness in B (linear).
                metallic_roughness.rgba[at + 0] = 255;
                metallic_roughness.rgba[at + 1] = byte(converted.roughness);
                metallic_roughness.rgba[at + 2] = byte(converted.metallic);
                metallic_roughness.rgba[at + 3] = 255;
                sum += glm::dvec3(converted.base_color);
            }
        }
        base.mean_linear_color = glm::vec3(sum / double(std::max<std::size_t>(1, std::size_t(shape.width) * shape.height)));
        const Texture sampler = scene.textures[std::size_t(mapping.texture)];
        auto add = [&](Image image) {
            scene.images.push_back(std::move(image));
            Texture texture = sampler;
            texture.image = std::uint32_t(scene.images.size() - 1);
            scene.textures.push_back(texture);
            TextureRef ref = mapping;
            ref.texture = int(scene.textures.size() - 1);
            return ref;
        };
        Material& material = scene.materials[source.material];
        material.base_color_texture = add(std::move(base));
        material.metallic_roughness_texture = add(std::move(metallic_roughness));
        // The factors are in the texels now.
        material.base_color = glm::vec3(1.0f);
        material.alpha = 1.0f;
        material.metallic = 1.0f;
        material.roughness = 1.0f;
    }
}

}  // namespace xilight::scene::gltf
