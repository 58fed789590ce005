#include "gpu/sampler.hpp"

#include <utility>

namespace xilight::gpu {

Sampler::Sampler(const Context& context, const SamplerSettings& settings, const std::string& name)
    : device_(context.device()), settings_(settings) {
    // Context enables no samplerAnisotropy, so anisotropyEnable stays off.
    const VkSamplerCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
        .magFilter = settings.mag_filter,
        .minFilter = settings.min_filter,
        .mipmapMode = settings.mipmaps ? settings.mipmap_mode : VK_SAMPLER_MIPMAP_MODE_NEAREST,
        .addressModeU = settings.wrap_u,
        .addressModeV = settings.wrap_v,
        .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,  // 2D textures only
        .anisotropyEnable = VK_FALSE,
        .maxAnisotropy = 1.0f,
        .minLod = 0.0f,
        // Level 0 for any LOD up to 0.25 under nearest level selection, while a
        // LOD above 0 still picks minFilter.
        .maxLod = settings.mipmaps ? VK_LOD_CLAMP_NONE : 0.25f,
        .borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK};
    const std::string what = "creating sampler '" + name + "'";
    check(vkCreateSampler(device_, &info, nullptr, &sampler_), what.c_str());
}

Sampler::Sampler(Sampler&& other) noexcept
    : device_(other.device_), sampler_(std::exchange(other.sampler_, VK_NULL_HANDLE)), settings_(other.settings_) {}

Sampler::~Sampler() {
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
}

}  // namespace xilight::gpu
