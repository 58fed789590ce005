// The Vulkan functions the graph calls, loaded through the engine's
// vkGetInstanceProcAddr: the library needs no global Vulkan symbol, so it
// works with volk, with VK_NO_PROTOTYPES and with any loader.
#pragma once

#include <vulkan/vulkan.h>

namespace xilight::graph {

#define XILIGHT_GRAPH_INSTANCE_FUNCTIONS(X) \
    X(vkGetDeviceProcAddr)                  \
    X(vkGetPhysicalDeviceProperties)        \
    X(vkGetPhysicalDeviceMemoryProperties)  \
    X(vkGetPhysicalDeviceQueueFamilyProperties) \
    X(vkGetPhysicalDeviceFormatProperties2)

#define XILIGHT_GRAPH_DEVICE_FUNCTIONS(X)     \
    X(vkCreateImage)                          \
    X(vkDestroyImage)                         \
    X(vkCreateImageView)                      \
    X(vkDestroyImageView)                     \
    X(vkCreateBuffer)                         \
    X(vkDestroyBuffer)                        \
    X(vkAllocateMemory)                       \
    X(vkFreeMemory)                           \
    X(vkMapMemory)                            \
    X(vkUnmapMemory)                          \
    X(vkBindImageMemory)                      \
    X(vkBindBufferMemory)                     \
    X(vkGetDeviceImageMemoryRequirements)     \
    X(vkGetDeviceBufferMemoryRequirements)    \
    X(vkCreateQueryPool)                      \
    X(vkDestroyQueryPool)                     \
    X(vkGetQueryPoolResults)                  \
    X(vkCreateDescriptorSetLayout)            \
    X(vkDestroyDescriptorSetLayout)           \
    X(vkCreateDescriptorPool)                 \
    X(vkDestroyDescriptorPool)                \
    X(vkAllocateDescriptorSets)               \
    X(vkUpdateDescriptorSets)                 \
    X(vkCmdResetQueryPool)                    \
    X(vkCmdWriteTimestamp2)                   \
    X(vkCmdPipelineBarrier2)                  \
    X(vkCmdBeginRendering)                    \
    X(vkCmdEndRendering)                      \
    X(vkCmdClearColorImage)                   \
    X(vkCmdClearDepthStencilImage)            \
    X(vkCmdFillBuffer)

// Only with VK_EXT_debug_utils enabled on the instance (null otherwise).
#define XILIGHT_GRAPH_DEBUG_FUNCTIONS(X) \
    X(vkSetDebugUtilsObjectNameEXT)      \
    X(vkCmdBeginDebugUtilsLabelEXT)      \
    X(vkCmdEndDebugUtilsLabelEXT)

struct VulkanFunctions {
#define XILIGHT_GRAPH_MEMBER(name) PFN_##name name = nullptr;
    XILIGHT_GRAPH_INSTANCE_FUNCTIONS(XILIGHT_GRAPH_MEMBER)
    XILIGHT_GRAPH_DEVICE_FUNCTIONS(XILIGHT_GRAPH_MEMBER)
    XILIGHT_GRAPH_DEBUG_FUNCTIONS(XILIGHT_GRAPH_MEMBER)
#undef XILIGHT_GRAPH_MEMBER

    // Loads every function; throws std::runtime_error naming the first one
    // the loader does not have (debug-utils functions only when `debug_utils`).
    static VulkanFunctions load(PFN_vkGetInstanceProcAddr get_instance_proc_addr, VkInstance instance,
                                VkDevice device, bool debug_utils);
};

}  // namespace xilight::graph
