// Internal to the glTF loader: the textures materials refer to, where they
// sample them (texture coordinate set, KHR_texture_transform), and the images
// behind them, decoded.
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace xilight::scene::gltf {

// Keeps the bytes of every image as they are (tinygltf's image callback):
// convert_images decodes the ones materials use, so that an undecodable
// image is reported with the loader's own message, naming the image.
bool keep_image_bytes(tinygltf::Image* image, int index, std::string* error, std::string* warning, int, int,
                      const unsigned char* bytes, int size, void*);

// A material's reference to a texture (`where` names it in messages:
// "material 0 'box' baseColorTexture"). Returns an absent reference, with a
// warning, for what cannot be sampled (a texture without an image the
// loader reads, a coordinate set beyond TEXCOORD_1).
template <class Info>
TextureRef texture_ref(const LoadContext& context, const Info& info, const std::string& where);

// The file's textures with their samplers, in file order.
std::vector<Texture> convert_textures(const LoadContext& context);

// The images `materials` use, decoded; others stay empty. Throws naming the
// file and the image when one cannot be decoded or is too large.
std::vector<Image> convert_images(const LoadContext& context, const std::vector<Texture>& textures,
                                  const std::vector<Material>& materials);

}  // namespace xilight::scene::gltf
