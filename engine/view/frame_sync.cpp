#include "view/frame_sync.hpp"

#include <stdexcept>

namespace xilight::view {

using gpu::check;

FrameSync::FrameSync(const gpu::Context& context, std::uint32_t frames_in_flight)
    : context_(context), slots_(frames_in_flight) {
    if (frames_in_flight == 0) throw std::invalid_argument("frames in flight must be at least 1");
    const VkDevice device = context.device();
    const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                       .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                       .queueFamilyIndex = context.queue_family()};
    try {
        check(vkCreateCommandPool(device, &pool, nullptr, &pool_), "creating the viewer's command pool");
        for (Slot& slot : slots_) {
            const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                    .commandPool = pool_,
                                                    .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                    .commandBufferCount = 1};
            const VkFenceCreateInfo fence{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            const VkSemaphoreCreateInfo semaphore{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
            check(vkAllocateCommandBuffers(device, &alloc, &slot.cmd), "allocating the viewer's command buffers");
            check(vkCreateFence(device, &fence, nullptr, &slot.fence), "creating a frame fence");
            check(vkCreateSemaphore(device, &semaphore, nullptr, &slot.acquired), "creating an acquire semaphore");
        }
    } catch (...) {
        release();
        throw;
    }
}

FrameSync::~FrameSync() { release(); }

void FrameSync::release() {
    const VkDevice device = context_.device();
    vkDeviceWaitIdle(device);
    for (Slot& slot : slots_) {
        if (slot.acquired) vkDestroySemaphore(device, slot.acquired, nullptr);
        if (slot.fence) vkDestroyFence(device, slot.fence, nullptr);
        slot = {};
    }
    if (pool_) vkDestroyCommandPool(device, pool_, nullptr);  // frees the command buffers
    pool_ = VK_NULL_HANDLE;
}

void FrameSync::wait(Slot& slot) {
    if (!slot.pending) return;
    check(vkWaitForFences(context_.device(), 1, &slot.fence, VK_TRUE, UINT64_MAX), "waiting for a frame");
    check(vkResetFences(context_.device(), 1, &slot.fence), "resetting a frame fence");
    slot.pending = false;
}

std::uint32_t FrameSync::begin_frame() {
    const auto slot = static_cast<std::uint32_t>(frames_++ % slots_.size());
    wait(slots_[slot]);
    return slot;
}

void FrameSync::submit(std::uint32_t index, const std::function<void(VkCommandBuffer)>& record, VkSemaphore rendered) {
    Slot& slot = slots_.at(index);
    check(vkResetCommandBuffer(slot.cmd, 0), "resetting the frame's command buffer");
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                         .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(slot.cmd, &begin), "beginning the frame's command buffer");
    record(slot.cmd);
    check(vkEndCommandBuffer(slot.cmd), "recording the frame");
    const VkSemaphoreSubmitInfo wait{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                     .semaphore = slot.acquired,
                                     .stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT};
    const VkSemaphoreSubmitInfo signal{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                       .semaphore = rendered,
                                       .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
    const VkCommandBufferSubmitInfo cmd{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = slot.cmd};
    const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                               .waitSemaphoreInfoCount = 1,
                               .pWaitSemaphoreInfos = &wait,
                               .commandBufferInfoCount = 1,
                               .pCommandBufferInfos = &cmd,
                               .signalSemaphoreInfoCount = 1,
                               .pSignalSemaphoreInfos = &signal};
    check(vkQueueSubmit2(context_.queue(), 1, &submit, slot.fence), "submitting the frame");
    slot.pending = true;
}

void FrameSync::wait_all() {
    for (Slot& slot : slots_) wait(slot);
}

}  // namespace xilight::view
