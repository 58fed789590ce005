// One frame in flight: a command buffer, the semaphore the acquire signals
// and a fence the viewer waits on before it touches the frame's resources
// again (uniforms, panel buffers, a rebuilt graph) and reads the timings.
#pragma once

#include "gpu/context.hpp"

#include <functional>

namespace xilight::view {

class FrameSync {
public:
    explicit FrameSync(const gpu::Context& context);
    ~FrameSync();
    FrameSync(const FrameSync&) = delete;
    FrameSync& operator=(const FrameSync&) = delete;

    VkSemaphore acquired() const { return acquired_; }
    // Records with `record`, then submits waiting for acquired() at colour
    // output (the swapchain import's initial stage) and signalling `rendered`.
    void submit(const std::function<void(VkCommandBuffer)>& record, VkSemaphore rendered);
    void wait();  // for the last submission to finish

private:
    void release();

    const gpu::Context& context_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkSemaphore acquired_ = VK_NULL_HANDLE;
    bool pending_ = false;
};

}  // namespace xilight::view
