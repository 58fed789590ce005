// The Vulkan functions this program calls, loaded at run time: libvulkan.so.1
// is opened with dlopen and everything comes from its vkGetInstanceProcAddr,
// so the binary has no Vulkan symbol to link (built with VK_NO_PROTOTYPES;
// the package test checks `nm -u`). The render graph gets the same
// vkGetInstanceProcAddr through DeviceContext and loads its own.
#pragma once

#include <vulkan/vulkan.h>

#define CONSUMER_GLOBAL_FUNCTIONS(X) \
    X(vkCreateInstance)              \
    X(vkEnumerateInstanceLayerProperties)

#define CONSUMER_INSTANCE_FUNCTIONS(X)         \
    X(vkDestroyInstance)                       \
    X(vkEnumeratePhysicalDevices)              \
    X(vkGetPhysicalDeviceProperties)           \
    X(vkGetPhysicalDeviceQueueFamilyProperties) \
    X(vkGetPhysicalDeviceMemoryProperties)     \
    X(vkGetPhysicalDeviceFeatures2)            \
    X(vkCreateDevice)                          \
    X(vkGetDeviceProcAddr)                     \
    X(vkCreateDebugUtilsMessengerEXT)          \
    X(vkDestroyDebugUtilsMessengerEXT)

#define CONSUMER_DEVICE_FUNCTIONS(X) \
    X(vkDestroyDevice)               \
    X(vkGetDeviceQueue)              \
    X(vkDeviceWaitIdle)              \
    X(vkCreateCommandPool)           \
    X(vkDestroyCommandPool)          \
    X(vkAllocateCommandBuffers)      \
    X(vkBeginCommandBuffer)          \
    X(vkEndCommandBuffer)            \
    X(vkResetCommandBuffer)          \
    X(vkCreateFence)                 \
    X(vkDestroyFence)                \
    X(vkWaitForFences)               \
    X(vkResetFences)                 \
    X(vkQueueSubmit2)                \
    X(vkCreateBuffer)                \
    X(vkDestroyBuffer)               \
    X(vkGetBufferMemoryRequirements) \
    X(vkAllocateMemory)              \
    X(vkFreeMemory)                  \
    X(vkMapMemory)                   \
    X(vkBindBufferMemory)            \
    X(vkCreateShaderModule)          \
    X(vkDestroyShaderModule)         \
    X(vkCreatePipelineLayout)        \
    X(vkDestroyPipelineLayout)       \
    X(vkCreateComputePipelines)      \
    X(vkCreateGraphicsPipelines)     \
    X(vkDestroyPipeline)             \
    X(vkCreateSampler)               \
    X(vkDestroySampler)              \
    X(vkCmdBindPipeline)             \
    X(vkCmdBindDescriptorSets)       \
    X(vkCmdPushConstants)            \
    X(vkCmdDispatch)                 \
    X(vkCmdDraw)                     \
    X(vkCmdSetViewport)              \
    X(vkCmdSetScissor)               \
    X(vkCmdCopyBuffer)               \
    X(vkCmdCopyImageToBuffer)

namespace consumer {

struct Vk {
    PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
#define CONSUMER_MEMBER(name) PFN_##name name = nullptr;
    CONSUMER_GLOBAL_FUNCTIONS(CONSUMER_MEMBER)
    CONSUMER_INSTANCE_FUNCTIONS(CONSUMER_MEMBER)
    CONSUMER_DEVICE_FUNCTIONS(CONSUMER_MEMBER)
#undef CONSUMER_MEMBER

    // dlopen("libvulkan.so.1") and the global functions; false when there is
    // no loader (then there is no device to run on).
    bool open();
    void load_instance(VkInstance instance);
    void load_device(VkDevice device);
};

// The one table, filled step by step as the instance and device are made.
extern Vk vk;

}  // namespace consumer
