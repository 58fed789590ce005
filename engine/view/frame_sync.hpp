// Frames in flight: for each, a command buffer, the semaphore its acquire
// signals and a fence the viewer waits on before it records into that frame's
// slot again (its uniforms, panel vertices, descriptor sets and timestamps).
#pragma once

#include "gpu/context.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace xilight::view {

class FrameSync {
public:
    FrameSync(const gpu::Context& context, std::uint32_t frames_in_flight);
    ~FrameSync();
    FrameSync(const FrameSync&) = delete;
    FrameSync& operator=(const FrameSync&) = delete;

    // The slot of the next frame, once the frame that last used it has finished.
    std::uint32_t begin_frame();
    VkSemaphore acquired(std::uint32_t slot) const { return slots_.at(slot).acquired; }
    // Records with `record`, then submits waiting for acquired(slot) at colour
    // output (the swapchain import's initial stage) and signalling `rendered`.
    void submit(std::uint32_t slot, const std::function<void(VkCommandBuffer)>& record, VkSemaphore rendered);
    void wait_all();  // for every submitted frame to finish
    std::uint32_t frames_in_flight() const { return static_cast<std::uint32_t>(slots_.size()); }

private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        VkSemaphore acquired = VK_NULL_HANDLE;
        bool pending = false;
    };
    void wait(Slot& slot);
    void release();

    const gpu::Context& context_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::vector<Slot> slots_;
    std::uint64_t frames_ = 0;
};

}  // namespace xilight::view
