#include "xilight/graph/vulkan_functions.hpp"

#include <stdexcept>
#include <string>

namespace xilight::graph {

VulkanFunctions VulkanFunctions::load(PFN_vkGetInstanceProcAddr get_instance_proc_addr, VkInstance instance,
                                      VkDevice device, bool debug_utils) {
    if (!get_instance_proc_addr) {
        throw std::runtime_error("DeviceContext::get_instance_proc_addr is not set: the render graph loads every Vulkan "
                                 "function through it (pass vkGetInstanceProcAddr)");
    }
    VulkanFunctions f;
    auto missing = [](const char* name) {
        throw std::runtime_error(std::string("the Vulkan loader has no ") + name + ", which the render graph needs");
    };
#define XILIGHT_GRAPH_LOAD_INSTANCE(name)                                                            \
    f.name = reinterpret_cast<PFN_##name>(get_instance_proc_addr(instance, #name));                \
    if (!f.name) missing(#name);
    XILIGHT_GRAPH_INSTANCE_FUNCTIONS(XILIGHT_GRAPH_LOAD_INSTANCE)
#undef XILIGHT_GRAPH_LOAD_INSTANCE
#define XILIGHT_GRAPH_LOAD_DEVICE(name)                                                              \
    f.name = reinterpret_cast<PFN_##name>(f.vkGetDeviceProcAddr(device, #name));                   \
    if (!f.name) missing(#name);
    XILIGHT_GRAPH_DEVICE_FUNCTIONS(XILIGHT_GRAPH_LOAD_DEVICE)
#undef XILIGHT_GRAPH_LOAD_DEVICE
    if (debug_utils) {
        // Instance-extension commands: the instance's loader has them.
#define XILIGHT_GRAPH_LOAD_DEBUG(name)                                                               \
    f.name = reinterpret_cast<PFN_##name>(get_instance_proc_addr(instance, #name));                \
    if (!f.name) missing(#name);
        XILIGHT_GRAPH_DEBUG_FUNCTIONS(XILIGHT_GRAPH_LOAD_DEBUG)
#undef XILIGHT_GRAPH_LOAD_DEBUG
    }
    return f;
}

}  // namespace xilight::graph
