#include "view/frame_sync.hpp"

namespace xilight::view {

using gpu::check;

FrameSync::FrameSync(const gpu::Context& context) : context_(context) {
    const VkDevice device = context.device();
    const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                       .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                       .queueFamilyIndex = context.queue_family()};
    check(vkCreateCommandPool(device, &pool, nullptr, &pool_), "creating the viewer's command pool");
    const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                            .commandPool = pool_,
                                            .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                            .commandBufferCount = 1};
    const VkFenceCreateInfo fence{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    const VkSemaphoreCreateInfo semaphore{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    try {
        check(vkAllocateCommandBuffers(device, &alloc, &cmd_), "allocating the viewer's command buffer");
        check(vkCreateFence(device, &fence, nullptr, &fence_), "creating the frame fence");
        check(vkCreateSemaphore(device, &semaphore, nullptr, &acquired_), "creating the acquire semaphore");
    } catch (...) {
        release();
        throw;
    }
}

FrameSync::~FrameSync() { release(); }

void FrameSync::release() {
    const VkDevice device = context_.device();
    vkDeviceWaitIdle(device);
    if (acquired_) vkDestroySemaphore(device, acquired_, nullptr);
    if (fence_) vkDestroyFence(device, fence_, nullptr);
    if (pool_) vkDestroyCommandPool(device, pool_, nullptr);  // frees the command buffer
    acquired_ = VK_NULL_HANDLE;
    fence_ = VK_NULL_HANDLE;
    pool_ = VK_NULL_HANDLE;
}

void FrameSync::submit(const std::function<void(VkCommandBuffer)>& record, VkSemaphore rendered) {
    check(vkResetCommandBuffer(cmd_, 0), "resetting the frame's command buffer");
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                         .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(cmd_, &begin), "beginning the frame's command buffer");
    record(cmd_);
    check(vkEndCommandBuffer(cmd_), "recording the frame");
    const VkSemaphoreSubmitInfo wait{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                     .semaphore = acquired_,
                                     .stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT};
    const VkSemaphoreSubmitInfo signal{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                       .semaphore = rendered,
                                       .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
    const VkCommandBufferSubmitInfo cmd{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd_};
    const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                               .waitSemaphoreInfoCount = 1,
                               .pWaitSemaphoreInfos = &wait,
                               .commandBufferInfoCount = 1,
                               .pCommandBufferInfos = &cmd,
                               .signalSemaphoreInfoCount = 1,
                               .pSignalSemaphoreInfos = &signal};
    check(vkQueueSubmit2(context_.queue(), 1, &submit, fence_), "submitting the frame");
    pending_ = true;
}

void FrameSync::wait() {
    if (!pending_) return;
    check(vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE, UINT64_MAX), "waiting for the frame");
    check(vkResetFences(context_.device(), 1, &fence_), "resetting the frame fence");
    pending_ = false;
}

}  // namespace xilight::view
