// How a material samples its textures, as glTF samplers describe it: plain
// data (Vulkan enums only, no device), so the glTF loader can compare and
// deduplicate samplers and tests need no GPU.
#pragma once

#include <vulkan/vulkan.h>

namespace xilight::gpu {

struct SamplerSettings {
    VkFilter mag_filter = VK_FILTER_LINEAR, min_filter = VK_FILTER_LINEAR;
    VkSamplerMipmapMode mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    // false: level 0 only (glTF NEAREST or LINEAR minFilter, without mipmaps);
    // mipmap_mode is then ignored.
    bool mipmaps = true;
    VkSamplerAddressMode wrap_u = VK_SAMPLER_ADDRESS_MODE_REPEAT, wrap_v = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    bool operator==(const SamplerSettings&) const = default;
};

// glTF sampler enums (magFilter 9728 NEAREST, 9729 LINEAR; minFilter also
// 9984..9987, the four mipmap modes; wrapS/wrapT 33071 CLAMP_TO_EDGE, 33648
// MIRRORED_REPEAT, 10497 REPEAT) as settings. -1, a property the file leaves
// unset, gets what glTF viewers use: linear, trilinear, repeat. Any other
// value throws std::runtime_error naming the property and the value.
SamplerSettings sampler_settings_from_gltf(int mag_filter, int min_filter, int wrap_s, int wrap_t);

}  // namespace xilight::gpu
