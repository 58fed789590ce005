#include "gpu/sampler_settings.hpp"

#include <stdexcept>
#include <string>

namespace xilight::gpu {
namespace {

constexpr int unset = -1;

[[noreturn]] void refuse(const char* property, int value, const char* allowed) {
    throw std::runtime_error("glTF sampler " + std::string(property) + " " + std::to_string(value) + " is not " +
                             allowed);
}

VkSamplerAddressMode wrap_from_gltf(int wrap, const char* property) {
    switch (wrap) {
    case unset:
    case 10497: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case 33071: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case 33648: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default: refuse(property, wrap, "CLAMP_TO_EDGE (33071), MIRRORED_REPEAT (33648) or REPEAT (10497)");
    }
}

}  // namespace

SamplerSettings sampler_settings_from_gltf(int mag_filter, int min_filter, int wrap_s, int wrap_t) {
    SamplerSettings s;
    switch (mag_filter) {
    case unset:
    case 9729: s.mag_filter = VK_FILTER_LINEAR; break;
    case 9728: s.mag_filter = VK_FILTER_NEAREST; break;
    default: refuse("magFilter", mag_filter, "NEAREST (9728) or LINEAR (9729)");
    }
    // minFilter: the filter within a level, then how levels are chosen.
    struct Min {
        VkFilter filter;
        bool mipmaps;
        VkSamplerMipmapMode mode;
    };
    Min m{};
    switch (min_filter) {
    case 9728: m = {VK_FILTER_NEAREST, false, VK_SAMPLER_MIPMAP_MODE_NEAREST}; break;
    case 9729: m = {VK_FILTER_LINEAR, false, VK_SAMPLER_MIPMAP_MODE_NEAREST}; break;
    case 9984: m = {VK_FILTER_NEAREST, true, VK_SAMPLER_MIPMAP_MODE_NEAREST}; break;  // NEAREST_MIPMAP_NEAREST
    case 9985: m = {VK_FILTER_LINEAR, true, VK_SAMPLER_MIPMAP_MODE_NEAREST}; break;   // LINEAR_MIPMAP_NEAREST
    case 9986: m = {VK_FILTER_NEAREST, true, VK_SAMPLER_MIPMAP_MODE_LINEAR}; break;   // NEAREST_MIPMAP_LINEAR
    case unset:
    case 9987: m = {VK_FILTER_LINEAR, true, VK_SAMPLER_MIPMAP_MODE_LINEAR}; break;    // LINEAR_MIPMAP_LINEAR
    default:
        refuse("minFilter", min_filter,
               "NEAREST (9728), LINEAR (9729) or one of the mipmap modes NEAREST_MIPMAP_NEAREST (9984), "
               "LINEAR_MIPMAP_NEAREST (9985), NEAREST_MIPMAP_LINEAR (9986), LINEAR_MIPMAP_LINEAR (9987)");
    }
    s.min_filter = m.filter;
    s.mipmaps = m.mipmaps;
    s.mipmap_mode = m.mode;
    s.wrap_u = wrap_from_gltf(wrap_s, "wrapS");
    s.wrap_v = wrap_from_gltf(wrap_t, "wrapT");
    return s;
}

}  // namespace xilight::gpu
