#include "scene/gltf_textures.hpp"

#include "image/image_io.hpp"
#include "image/texture_decode.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <span>

namespace xilight::scene::gltf {

namespace {

constexpr const char* texture_transform_extension = "KHR_texture_transform";

// Only texture coordinate sets the vertices carry (scene::Vertex).
constexpr int max_texcoord = 1;

bool is_finite_number(const tinygltf::Value& v) { return v.IsNumber() && std::isfinite(v.GetNumberAsDouble()); }

glm::vec2 read_pair(const LoadContext& context, const tinygltf::Value& extension, const char* name, glm::vec2 fallback,
                    const std::string& where) {
    if (!extension.Has(name)) return fallback;
    const tinygltf::Value& value = extension.Get(name);
    if (!value.IsArray() || value.ArrayLen() != 2 || !is_finite_number(value.Get(0)) || !is_finite_number(value.Get(1))) {
        context.fail(where + ": " + texture_transform_extension + "." + name + " must be an array of two numbers");
    }
    return {float(value.Get(0).GetNumberAsDouble()), float(value.Get(1).GetNumberAsDouble())};
}

// KHR_texture_transform: uv' = translation * rotation * scale * (uv, 1); the
// rotation turns the texture counter-clockwise as seen in the image.
glm::mat3 texture_transform(const LoadContext& context, const tinygltf::Value& extension, const std::string& where) {
    if (!extension.IsObject()) context.fail(where + ": " + texture_transform_extension + " is not an object");
    const glm::vec2 offset = read_pair(context, extension, "offset", glm::vec2(0.0f), where);
    const glm::vec2 scale = read_pair(context, extension, "scale", glm::vec2(1.0f), where);
    float rotation = 0.0f;
    if (extension.Has("rotation")) {
        if (!is_finite_number(extension.Get("rotation"))) {
            context.fail(where + ": " + texture_transform_extension + ".rotation must be a number");
        }
        rotation = float(extension.Get("rotation").GetNumberAsDouble());
    }
    const float c = std::cos(rotation), s = std::sin(rotation);
    const glm::mat3 translate(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset.x, offset.y, 1.0f);
    const glm::mat3 rotate(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat3 scaled(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
    return translate * rotate * scaled;
}

// The enums glTF allows (-1: the property is absent).
void check_sampler(const LoadContext& context, const tinygltf::Sampler& sampler, const std::string& name) {
    auto allowed = [](int value, std::initializer_list<int> values) {
        return std::find(values.begin(), values.end(), value) != values.end();
    };
    if (!allowed(sampler.magFilter, {-1, 9728, 9729})) {
        context.fail(name + ": magFilter " + std::to_string(sampler.magFilter) + " is not NEAREST (9728) or LINEAR (9729)");
    }
    if (!allowed(sampler.minFilter, {-1, 9728, 9729, 9984, 9985, 9986, 9987})) {
        context.fail(name + ": minFilter " + std::to_string(sampler.minFilter) + " is not a glTF filter (9728, 9729, 9984-9987)");
    }
    for (const auto& [axis, wrap] : {std::pair{"wrapS", sampler.wrapS}, std::pair{"wrapT", sampler.wrapT}}) {
        if (!allowed(wrap, {33071, 33648, 10497})) {
            context.fail(name + ": " + axis + " " + std::to_string(wrap) +
                         " is not CLAMP_TO_EDGE (33071), MIRRORED_REPEAT (33648) or REPEAT (10497)");
        }
    }
}

glm::vec3 mean_linear_color(const image::DecodedTexture& decoded) {
    glm::dvec3 sum(0.0);
    float table[256];
    for (int i = 0; i < 256; ++i) table[i] = image::srgb_decode(std::uint8_t(i));
    for (std::size_t i = 0; i < decoded.rgba.size(); i += 4) {
        sum += glm::dvec3(table[decoded.rgba[i]], table[decoded.rgba[i + 1]], table[decoded.rgba[i + 2]]);
    }
    return glm::vec3(sum / double(std::max<std::size_t>(1, decoded.rgba.size() / 4)));
}

}  // namespace

bool keep_image_bytes(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
    image->image.assign(bytes, bytes + std::max(size, 0));
    image->width = image->height = image->component = image->bits = 0;
    return true;
}

template <class Info>
TextureRef texture_ref(const LoadContext& context, const Info& info, const std::string& where) {
    TextureRef ref;
    if (info.index < 0) return ref;
    const auto& textures = context.model.textures;
    if (std::size_t(info.index) >= textures.size()) {
        context.fail(where + " refers to texture " + std::to_string(info.index) + ", but the file has " +
                     std::to_string(textures.size()) + " textures");
    }
    if (textures[std::size_t(info.index)].source < 0) {
        context.warn(where + ": texture " + std::to_string(info.index) +
                     " has no PNG or JPEG source (its extension's image format is not supported); the texture is ignored");
        return ref;
    }
    int texcoord = info.texCoord;
    if (const auto found = info.extensions.find(texture_transform_extension); found != info.extensions.end()) {
        ref.transform = texture_transform(context, found->second, where);
        if (found->second.Has("texCoord") && found->second.Get("texCoord").IsInt()) {
            texcoord = found->second.Get("texCoord").GetNumberAsInt();
        }
    }
    if (texcoord < 0 || texcoord > max_texcoord) {
        context.warn(where + " uses TEXCOORD_" + std::to_string(texcoord) +
                     "; only TEXCOORD_0 and TEXCOORD_1 are read, so the texture is ignored");
        return ref;
    }
    ref.texture = info.index;
    ref.texcoord = std::uint32_t(texcoord);
    return ref;
}

template TextureRef texture_ref(const LoadContext&, const tinygltf::TextureInfo&, const std::string&);
template TextureRef texture_ref(const LoadContext&, const tinygltf::NormalTextureInfo&, const std::string&);
template TextureRef texture_ref(const LoadContext&, const tinygltf::OcclusionTextureInfo&, const std::string&);

std::vector<Texture> convert_textures(const LoadContext& context) {
    const auto& model = context.model;
    std::vector<Texture> textures;
    for (std::size_t i = 0; i < model.textures.size(); ++i) {
        const tinygltf::Texture& source = model.textures[i];
        const std::string name = describe("texture", int(i), source.name);
        Texture texture;
        if (source.source >= 0) {
            if (std::size_t(source.source) >= model.images.size()) {
                context.fail(name + " refers to image " + std::to_string(source.source) + ", but the file has " +
                             std::to_string(model.images.size()) + " images");
            }
            texture.image = std::uint32_t(source.source);
        }
        if (source.sampler >= 0) {
            if (std::size_t(source.sampler) >= model.samplers.size()) {
                context.fail(name + " refers to sampler " + std::to_string(source.sampler) + ", but the file has " +
                             std::to_string(model.samplers.size()) + " samplers");
            }
            const tinygltf::Sampler& sampler = model.samplers[std::size_t(source.sampler)];
            check_sampler(context, sampler, describe("sampler", source.sampler, sampler.name));
            texture.mag_filter = sampler.magFilter;
            texture.min_filter = sampler.minFilter;
            texture.wrap_s = sampler.wrapS;
            texture.wrap_t = sampler.wrapT;
        }
        textures.push_back(texture);
    }
    return textures;
}

std::vector<Image> convert_images(const LoadContext& context, const std::vector<Texture>& textures,
                                  const std::vector<Material>& materials) {
    const auto& model = context.model;
    std::vector<bool> used(model.images.size(), false);
    for (const Material& m : materials) {
        for (const TextureSlot& slot : m.texture_slots()) {
            if (slot.ref->present()) used[textures[std::size_t(slot.ref->texture)].image] = true;
        }
    }
    std::vector<Image> images(model.images.size());
    for (std::size_t i = 0; i < images.size(); ++i) {
        const tinygltf::Image& source = model.images[i];
        Image& image = images[i];
        image.name = describe("image", int(i), source.name);
        if (!source.uri.empty() && source.uri.rfind("data:", 0) != 0) image.name += " (" + source.uri + ")";
        if (!used[i]) continue;
        const std::span<const std::uint8_t> bytes = source.image;  // as keep_image_bytes kept them
        if (bytes.empty()) {
            const bool external = !source.uri.empty() && source.uri.rfind("data:", 0) != 0;
            context.fail(image.name + (external ? ": the image file cannot be read (beside the scene file)"
                                                : ": the image has no data"));
        }
        try {
            image::DecodedTexture decoded = image::decode_texture(bytes);
            image.width = decoded.width;
            image.height = decoded.height;
            image.mean_linear_color = mean_linear_color(decoded);
            image.rgba = std::move(decoded.rgba);
        } catch (const image::TextureDecodeError& e) {
            context.fail(image.name + ": " + e.what());
        }
    }
    return images;
}

}  // namespace xilight::scene::gltf
