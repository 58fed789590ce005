#include "render/samplers.hpp"

namespace xilight::render {

using gpu::check;

Samplers::Samplers(const gpu::Context& context) : device_(context.device()) {
    auto make = [&](VkFilter filter, const char* what) {
        const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                       .magFilter = filter, .minFilter = filter,
                                       .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                       .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
        VkSampler sampler = VK_NULL_HANDLE;
        check(vkCreateSampler(device_, &info, nullptr, &sampler), what);
        return sampler;
    };
    handles_.nearest = make(VK_FILTER_NEAREST, "creating the nearest sampler");
    try {
        handles_.linear = make(VK_FILTER_LINEAR, "creating the linear sampler");
    } catch (...) {
        vkDestroySampler(device_, handles_.nearest, nullptr);
        throw;
    }
}

Samplers::~Samplers() {
    vkDestroySampler(device_, handles_.linear, nullptr);
    vkDestroySampler(device_, handles_.nearest, nullptr);
}

}  // namespace xilight::render
