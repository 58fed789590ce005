// A VkSampler made from SamplerSettings (a glTF sampler), for materials'
// textures.
#pragma once

#include "gpu/context.hpp"
#include "gpu/sampler_settings.hpp"

#include <string>

namespace xilight::gpu {

class Sampler {
public:
    // Without mipmaps it samples level 0 only, but still tells magnification
    // from minification (maxLod 0.25 with nearest level selection, as the
    // Vulkan spec advises for OpenGL's NEAREST and LINEAR minification).
    // No anisotropic filtering: Context does not enable samplerAnisotropy.
    Sampler(const Context& context, const SamplerSettings& settings, const std::string& name);
    ~Sampler();
    Sampler(Sampler&& other) noexcept;
    Sampler& operator=(Sampler&&) = delete;
    Sampler(const Sampler&) = delete;

    VkSampler handle() const { return sampler_; }
    const SamplerSettings& settings() const { return settings_; }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    SamplerSettings settings_;
};

}  // namespace xilight::gpu
