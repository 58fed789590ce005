#include "device.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <utility>

namespace consumer {
namespace {

std::size_t messages = 0;  // the callback runs on the threads that call Vulkan: here, one

}  // namespace

std::size_t validation_messages() { return messages; }

void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(result));
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    // The loader's own remarks are not validation messages.
    if (data->pMessageIdName && std::strcmp(data->pMessageIdName, "Loader Message") == 0) return VK_FALSE;
    ++messages;
    std::fprintf(stderr, "vulkan validation: %s\n", data->pMessage);
    return VK_FALSE;
}

Device::Device() {
    try {
        create();
    } catch (...) {
        release();
        throw;
    }
}

void Device::create() {
    if (!vk.open()) throw NoDevice("no Vulkan loader (libvulkan.so.1)");
    std::uint32_t count = 0;
    vk.vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vk.vkEnumerateInstanceLayerProperties(&count, layers.data());
    bool validation = false;
    for (const auto& l : layers) validation = validation || std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;
    if (!validation) throw NoDevice("VK_LAYER_KHRONOS_validation is not installed");

    const VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .apiVersion = VK_API_VERSION_1_3};
    // Synchronization validation is off by default: ask for it.
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    const VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                           .enabledValidationFeatureCount = 1,
                                           .pEnabledValidationFeatures = enables};
    VkDebugUtilsMessengerCreateInfoEXT messenger{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .pNext = &features,  // also catches messages of vkCreateInstance itself
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = &Device::on_message};
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    const VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                    .pNext = &messenger,
                                    .pApplicationInfo = &app,
                                    .enabledLayerCount = 1,
                                    .ppEnabledLayerNames = &layer,
                                    .enabledExtensionCount = 1,
                                    .ppEnabledExtensionNames = &extension};
    if (vk.vkCreateInstance(&info, nullptr, &instance_) != VK_SUCCESS) throw NoDevice("no Vulkan 1.3 instance");
    vk.load_instance(instance_);
    messenger.pNext = nullptr;
    check(vk.vkCreateDebugUtilsMessengerEXT(instance_, &messenger, nullptr, &messenger_), "creating the messenger");

    vk.vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vk.vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties props;
        vk.vkGetPhysicalDeviceProperties(d, &props);
        if (props.apiVersion < VK_API_VERSION_1_3 || physical_) continue;
        physical_ = d;
        name_ = props.deviceName;
    }
    if (!physical_) throw NoDevice("no Vulkan 1.3 device");
    vk.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vk.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    family_ = count;
    for (std::uint32_t i = 0; i < count && family_ == count; ++i) {
        const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & needed) == needed) family_ = i;
    }
    if (family_ == count) throw NoDevice(name_ + " has no graphics and compute queue");
    // What the graph needs: synchronization2 and dynamic rendering; maintenance4
    // for glslang's SPIR-V 1.6 workgroup sizes.
    VkPhysicalDeviceVulkan13Features v13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                         .synchronization2 = VK_TRUE,
                                         .dynamicRendering = VK_TRUE,
                                         .maintenance4 = VK_TRUE};
    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queue{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                        .queueFamilyIndex = family_,
                                        .queueCount = 1,
                                        .pQueuePriorities = &priority};
    const VkDeviceCreateInfo device_info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                         .pNext = &v13,
                                         .queueCreateInfoCount = 1,
                                         .pQueueCreateInfos = &queue};
    check(vk.vkCreateDevice(physical_, &device_info, nullptr, &device_), "creating the device");
    vk.load_device(device_);
    vk.vkGetDeviceQueue(device_, family_, 0, &queue_);
    const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                       .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                       .queueFamilyIndex = family_};
    check(vk.vkCreateCommandPool(device_, &pool, nullptr, &pool_), "creating a command pool");
}

Device::~Device() { release(); }

void Device::release() {
    if (device_) {
        vk.vkDeviceWaitIdle(device_);
        if (pool_) vk.vkDestroyCommandPool(device_, pool_, nullptr);
        vk.vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) vk.vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    if (instance_) vk.vkDestroyInstance(instance_, nullptr);
    pool_ = VK_NULL_HANDLE;
    device_ = VK_NULL_HANDLE;
    messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
}

xilight::graph::DeviceContext Device::graph_device() const {
    return {.instance = instance_,
            .physical_device = physical_,
            .device = device_,
            .queue_family = family_,
            .debug_utils = true,
            .get_instance_proc_addr = vk.vkGetInstanceProcAddr};
}

std::uint32_t Device::host_memory_type(std::uint32_t allowed) const {
    VkPhysicalDeviceMemoryProperties props;
    vk.vkGetPhysicalDeviceMemoryProperties(physical_, &props);
    const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    throw std::runtime_error("no host-visible coherent memory");
}

void Device::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
    const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                            .commandPool = pool_,
                                            .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                            .commandBufferCount = 1};
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vk.vkAllocateCommandBuffers(device_, &alloc, &cmd), "allocating a command buffer");
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    check(vk.vkBeginCommandBuffer(cmd, &begin), "beginning a command buffer");
    record(cmd);
    check(vk.vkEndCommandBuffer(cmd), "ending a command buffer");
    const VkCommandBufferSubmitInfo cmd_info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd};
    const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                               .commandBufferInfoCount = 1,
                               .pCommandBufferInfos = &cmd_info};
    check(vk.vkQueueSubmit2(queue_, 1, &submit, VK_NULL_HANDLE), "submitting");
    check(vk.vkDeviceWaitIdle(device_), "waiting for the device");
    // Freed with the pool.
}

HostBuffer::HostBuffer(const Device& device, VkDeviceSize size) : device_(device.device()), size_(size) {
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                  .size = size,
                                  .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT};
    check(vk.vkCreateBuffer(device_, &info, nullptr, &buffer_), "creating a readback buffer");
    VkMemoryRequirements req;
    vk.vkGetBufferMemoryRequirements(device_, buffer_, &req);
    const VkMemoryAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                     .allocationSize = req.size,
                                     .memoryTypeIndex = device.host_memory_type(req.memoryTypeBits)};
    check(vk.vkAllocateMemory(device_, &alloc, nullptr, &memory_), "allocating a readback buffer");
    check(vk.vkBindBufferMemory(device_, buffer_, memory_, 0), "binding a readback buffer");
    check(vk.vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), "mapping a readback buffer");
    std::memset(mapped_, 0xff, size);  // NaNs: a value never written cannot pass by luck
}

HostBuffer::HostBuffer(HostBuffer&& o) noexcept
    : device_(o.device_), buffer_(std::exchange(o.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)), size_(o.size_), mapped_(o.mapped_) {}

HostBuffer::~HostBuffer() {
    if (buffer_) vk.vkDestroyBuffer(device_, buffer_, nullptr);
    if (memory_) vk.vkFreeMemory(device_, memory_, nullptr);
}

xilight::graph::ImportedBuffer HostBuffer::import(const std::string& name) const {
    xilight::graph::ImportedBuffer imported;
    imported.desc = {name, size_};
    imported.buffer = buffer_;
    imported.initial = xilight::graph::state_after(xilight::graph::Usage::host_read);  // the host read it last
    imported.final = xilight::graph::state_after(xilight::graph::Usage::host_read);
    return imported;
}

}  // namespace consumer
