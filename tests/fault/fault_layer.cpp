// VK_LAYER_XILIGHT_fault_injection: a Vulkan layer, for tests only, that makes
// chosen Vulkan calls fail the way a real device does, so that the renderer's
// error paths run on lavapipe. XILIGHT_FAULT picks the fault:
//   device-lost           vkQueueSubmit, vkQueueSubmit2 and vkWaitForFences
//                         return VK_ERROR_DEVICE_LOST
//   out-of-device-memory  vkAllocateMemory returns VK_ERROR_OUT_OF_DEVICE_MEMORY
//   missing-features      the device reports no synchronization2 and no
//                         dynamicRendering
//   feature-not-present   vkCreateDevice returns VK_ERROR_FEATURE_NOT_PRESENT
// XILIGHT_FAULT_AFTER=N lets the first N calls of the faulty kind succeed
// (default 0); every later one fails, as on a lost device.
//
// The layer keeps one set of next-in-chain function pointers, refreshed by
// each vkCreateInstance and vkCreateDevice: xilight creates one instance and
// one device at a time.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace {

enum class Fault { none, device_lost, out_of_device_memory, missing_features, feature_not_present };

Fault configured_fault() {
    const char* name = std::getenv("XILIGHT_FAULT");
    const std::string_view fault = name ? name : "";
    if (fault == "device-lost") return Fault::device_lost;
    if (fault == "out-of-device-memory") return Fault::out_of_device_memory;
    if (fault == "missing-features") return Fault::missing_features;
    if (fault == "feature-not-present") return Fault::feature_not_present;
    // A misspelt fault would make a test pass for the wrong reason.
    if (!fault.empty()) std::fprintf(stderr, "VK_LAYER_XILIGHT_fault_injection: unknown XILIGHT_FAULT '%s'\n", name);
    return Fault::none;
}

const Fault fault = configured_fault();
const long calls_that_succeed = std::getenv("XILIGHT_FAULT_AFTER") ? std::atol(std::getenv("XILIGHT_FAULT_AFTER")) : 0;
std::atomic<long> faulty_kind_calls{0};

// True when this call of the faulty kind is to fail.
bool fails_now(Fault kind) { return fault == kind && faulty_kind_calls.fetch_add(1) >= calls_that_succeed; }

PFN_vkGetInstanceProcAddr next_instance_proc = nullptr;
PFN_vkGetDeviceProcAddr next_device_proc = nullptr;
PFN_vkGetPhysicalDeviceFeatures2 next_features2 = nullptr;
PFN_vkQueueSubmit next_submit = nullptr;
PFN_vkQueueSubmit2 next_submit2 = nullptr;
PFN_vkWaitForFences next_wait = nullptr;
PFN_vkAllocateMemory next_allocate = nullptr;

// The loader's link in the pNext chain of a create-info.
template <typename LinkInfo>
LinkInfo* find_link(const void* next, VkStructureType type) {
    auto* info = static_cast<LinkInfo*>(const_cast<void*>(next));
    while (info && !(info->sType == type && info->function == VK_LAYER_LINK_INFO)) {
        info = static_cast<LinkInfo*>(const_cast<void*>(info->pNext));
    }
    return info;
}

VKAPI_ATTR VkResult VKAPI_CALL create_instance(const VkInstanceCreateInfo* info, const VkAllocationCallbacks* allocator,
                                               VkInstance* instance) {
    auto* link = find_link<VkLayerInstanceCreateInfo>(info->pNext, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    next_instance_proc = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;  // the next layer finds its own link
    auto create = reinterpret_cast<PFN_vkCreateInstance>(next_instance_proc(VK_NULL_HANDLE, "vkCreateInstance"));
    const VkResult result = create(info, allocator, instance);
    if (result == VK_SUCCESS) {
        next_features2 = reinterpret_cast<PFN_vkGetPhysicalDeviceFeatures2>(
            next_instance_proc(*instance, "vkGetPhysicalDeviceFeatures2"));
    }
    return result;
}

VKAPI_ATTR void VKAPI_CALL get_features2(VkPhysicalDevice physical, VkPhysicalDeviceFeatures2* features) {
    next_features2(physical, features);
    if (fault != Fault::missing_features) return;
    for (auto* s = static_cast<VkBaseOutStructure*>(features->pNext); s; s = s->pNext) {
        if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES) {
            auto* v13 = reinterpret_cast<VkPhysicalDeviceVulkan13Features*>(s);
            v13->synchronization2 = VK_FALSE;
            v13->dynamicRendering = VK_FALSE;
        }
    }
}

VKAPI_ATTR VkResult VKAPI_CALL create_device(VkPhysicalDevice physical, const VkDeviceCreateInfo* info,
                                             const VkAllocationCallbacks* allocator, VkDevice* device) {
    auto* link = find_link<VkLayerDeviceCreateInfo>(info->pNext, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    PFN_vkGetInstanceProcAddr instance_proc = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    next_device_proc = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    if (fails_now(Fault::feature_not_present)) return VK_ERROR_FEATURE_NOT_PRESENT;
    auto create = reinterpret_cast<PFN_vkCreateDevice>(instance_proc(VK_NULL_HANDLE, "vkCreateDevice"));
    const VkResult result = create(physical, info, allocator, device);
    if (result == VK_SUCCESS) {
        next_submit = reinterpret_cast<PFN_vkQueueSubmit>(next_device_proc(*device, "vkQueueSubmit"));
        next_submit2 = reinterpret_cast<PFN_vkQueueSubmit2>(next_device_proc(*device, "vkQueueSubmit2"));
        next_wait = reinterpret_cast<PFN_vkWaitForFences>(next_device_proc(*device, "vkWaitForFences"));
        next_allocate = reinterpret_cast<PFN_vkAllocateMemory>(next_device_proc(*device, "vkAllocateMemory"));
    }
    return result;
}

VKAPI_ATTR VkResult VKAPI_CALL queue_submit(VkQueue queue, uint32_t count, const VkSubmitInfo* submits, VkFence fence) {
    if (fails_now(Fault::device_lost)) return VK_ERROR_DEVICE_LOST;
    return next_submit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL queue_submit2(VkQueue queue, uint32_t count, const VkSubmitInfo2* submits,
                                             VkFence fence) {
    if (fails_now(Fault::device_lost)) return VK_ERROR_DEVICE_LOST;
    return next_submit2(queue, count, submits, fence);
}

// A lost device also fails every wait; it does not count as a call of its own.
VKAPI_ATTR VkResult VKAPI_CALL wait_for_fences(VkDevice device, uint32_t count, const VkFence* fences, VkBool32 all,
                                               uint64_t timeout) {
    if (fault == Fault::device_lost && faulty_kind_calls.load() > calls_that_succeed) return VK_ERROR_DEVICE_LOST;
    return next_wait(device, count, fences, all, timeout);
}

VKAPI_ATTR VkResult VKAPI_CALL allocate_memory(VkDevice device, const VkMemoryAllocateInfo* info,
                                               const VkAllocationCallbacks* allocator, VkDeviceMemory* memory) {
    if (fails_now(Fault::out_of_device_memory)) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return next_allocate(device, info, allocator, memory);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL get_device_proc(VkDevice device, const char* name);

// The device-level functions this layer wraps, or null.
PFN_vkVoidFunction own_device_function(const char* name) {
    const std::string_view n = name;
    if (n == "vkGetDeviceProcAddr") return reinterpret_cast<PFN_vkVoidFunction>(&get_device_proc);
    if (n == "vkQueueSubmit") return reinterpret_cast<PFN_vkVoidFunction>(&queue_submit);
    if (n == "vkQueueSubmit2" || n == "vkQueueSubmit2KHR") return reinterpret_cast<PFN_vkVoidFunction>(&queue_submit2);
    if (n == "vkWaitForFences") return reinterpret_cast<PFN_vkVoidFunction>(&wait_for_fences);
    if (n == "vkAllocateMemory") return reinterpret_cast<PFN_vkVoidFunction>(&allocate_memory);
    return nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL get_device_proc(VkDevice device, const char* name) {
    if (PFN_vkVoidFunction own = own_device_function(name)) return own;
    return next_device_proc(device, name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL get_instance_proc(VkInstance instance, const char* name) {
    const std::string_view n = name;
    if (n == "vkGetInstanceProcAddr") return reinterpret_cast<PFN_vkVoidFunction>(&get_instance_proc);
    if (n == "vkCreateInstance") return reinterpret_cast<PFN_vkVoidFunction>(&create_instance);
    if (n == "vkCreateDevice") return reinterpret_cast<PFN_vkVoidFunction>(&create_device);
    if (n == "vkGetPhysicalDeviceFeatures2" || n == "vkGetPhysicalDeviceFeatures2KHR") {
        return reinterpret_cast<PFN_vkVoidFunction>(&get_features2);
    }
    if (PFN_vkVoidFunction own = own_device_function(name)) return own;
    return next_instance_proc ? next_instance_proc(instance, name) : nullptr;
}

}  // namespace

// The loader's entry point into the layer (loader-layer interface version 2).
extern "C" __attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* interface) {
    if (interface->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT || interface->loaderLayerInterfaceVersion < 2) {
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    interface->loaderLayerInterfaceVersion = 2;
    interface->pfnGetInstanceProcAddr = &get_instance_proc;
    interface->pfnGetDeviceProcAddr = &get_device_proc;
    interface->pfnGetPhysicalDeviceProcAddr = nullptr;
    return VK_SUCCESS;
}
