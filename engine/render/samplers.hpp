// The samplers the passes declare with their uses (so they exist before the graph).
#pragma once

#include "gpu/context.hpp"

#include <vulkan/vulkan.h>

namespace xilight::render {

// The handles, as the frame's declaration takes them (fakes in the GPU-free tests).
struct FrameSamplers {
    VkSampler nearest = VK_NULL_HANDLE;  // texelFetch of the shadow textures
    VkSampler linear = VK_NULL_HANDLE;   // the probes' atlases, clamped (their tiles have borders)
};

class Samplers {
public:
    explicit Samplers(const gpu::Context& context);
    ~Samplers();
    Samplers(const Samplers&) = delete;
    Samplers& operator=(const Samplers&) = delete;
    const FrameSamplers& handles() const { return handles_; }

private:
    VkDevice device_;
    FrameSamplers handles_;
};

}  // namespace xilight::render
