#include "gpu/context.hpp"

#include "text/one_line.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace xilight::gpu {
namespace {

bool has_layer(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool has_instance_extension(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, exts.data());
    for (const auto& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

const char* type_name(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
    }
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
    std::uint32_t count = 0;
    check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "listing Vulkan devices");
    std::vector<VkPhysicalDevice> devices(count);
    check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "listing Vulkan devices");
    return devices;
}

bool supports_vulkan_1_3(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    return props.apiVersion >= VK_API_VERSION_1_3;
}

}  // namespace

void check(VkResult result, const char* what_was_done) {
    if (result != VK_SUCCESS) throw graph::VulkanError(what_was_done, result);
}

Context::Context(const ContextOptions& options) {
    try {
        create_instance(options);
        const char* env = std::getenv("XILIGHT_DEVICE");
        pick_device(!options.device.empty() ? options.device : (env ? env : ""));
        create_device(options);
    } catch (...) {
        release();
        throw;
    }
}

Context::~Context() { release(); }

void Context::release() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    device_ = VK_NULL_HANDLE;
    pool_ = VK_NULL_HANDLE;
    messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    // The loader's own remarks (e.g. that VK_INSTANCE_LAYERS added a layer)
    // are not validation messages: they must not fail a --validate run.
    if (data->pMessageIdName && std::strcmp(data->pMessageIdName, "Loader Message") == 0) {
        // They quote the environment and manifest paths: text from outside.
        std::fprintf(stderr, "xilight: note: Vulkan loader: %s\n", text::one_line(data->pMessage).c_str());
        return VK_FALSE;
    }
    static_cast<Context*>(self)->messages_++;
    std::fprintf(stderr, "vulkan validation: %s\n", text::one_line(data->pMessage).c_str());
    return VK_FALSE;
}

void Context::create_instance(const ContextOptions& options) {
    std::vector<const char*> layers;
    std::vector<const char*> extensions = options.instance_extensions;
    if (options.validation) {
        if (!has_layer("VK_LAYER_KHRONOS_validation")) {
            throw std::runtime_error(
                "validation was asked for but VK_LAYER_KHRONOS_validation is not installed "
                "(Debian: apt-get install vulkan-validationlayers)");
        }
        layers.push_back("VK_LAYER_KHRONOS_validation");
    }
    debug_utils_ = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debug_utils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

    const VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                                .pApplicationName = "xilight",
                                .pEngineName = "xilight",
                                .apiVersion = VK_API_VERSION_1_3};
    const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    const VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                           .enabledValidationFeatureCount = 1,
                                           .pEnabledValidationFeatures = enables};
    const VkDebugUtilsMessengerCreateInfoEXT messenger{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .pNext = options.validation ? &features : nullptr,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = &Context::on_message,
        .pUserData = this};
    const void* next = debug_utils_ ? static_cast<const void*>(&messenger)
                                    : (options.validation ? static_cast<const void*>(&features) : nullptr);
    const VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                    .pNext = next,
                                    .pApplicationInfo = &app,
                                    .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
                                    .ppEnabledLayerNames = layers.data(),
                                    .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
                                    .ppEnabledExtensionNames = extensions.data()};
    check(vkCreateInstance(&info, nullptr, &instance_), "creating the Vulkan 1.3 instance");
    if (debug_utils_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        VkDebugUtilsMessengerCreateInfoEXT standalone = messenger;
        standalone.pNext = nullptr;  // the validation features belonged to instance creation only
        check(create(instance_, &standalone, nullptr, &messenger_), "creating the debug messenger");
    }
}

void Context::pick_device(const std::string& preference) {
    const auto devices = physical_devices(instance_);
    std::vector<VkPhysicalDevice> usable;
    for (VkPhysicalDevice d : devices)
        if (supports_vulkan_1_3(d)) usable.push_back(d);
    if (usable.empty()) throw std::runtime_error("no Vulkan 1.3 device found (install mesa-vulkan-drivers for lavapipe)");
    auto name_of = [](VkPhysicalDevice d) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(d, &props);
        return std::string(props.deviceName);
    };
    if (!preference.empty()) {
        const bool is_index = preference.find_first_not_of("0123456789") == std::string::npos;
        for (std::size_t i = 0; i < usable.size() && !physical_; ++i) {
            if (is_index ? std::to_string(i) == preference : name_of(usable[i]).find(preference) != std::string::npos)
                physical_ = usable[i];
        }
        if (!physical_) throw std::runtime_error("no Vulkan 1.3 device matches '" + preference + "'");
    } else {
        for (VkPhysicalDeviceType wanted : {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU}) {
            for (VkPhysicalDevice d : usable) {
                VkPhysicalDeviceProperties props;
                vkGetPhysicalDeviceProperties(d, &props);
                if (!physical_ && props.deviceType == wanted) physical_ = d;
            }
        }
        if (!physical_) physical_ = usable.front();
    }
    VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
    vkGetPhysicalDeviceProperties2(physical_, &props);
    device_name_ = props.properties.deviceName;
    driver_info_ = std::string(driver.driverName) + " " + driver.driverInfo;
    max_image_dimension_ = props.properties.limits.maxImageDimension2D;
    framebuffer_sample_counts_ =
        props.properties.limits.framebufferColorSampleCounts & props.properties.limits.framebufferDepthSampleCounts;
}

void Context::create_device(const ContextOptions& options) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    queue_family_ = count;
    for (std::uint32_t i = 0; i < count && queue_family_ == count; ++i) {
        const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & needed) == needed) queue_family_ = i;
    }
    if (queue_family_ == count) throw std::runtime_error(device_name_ + " has no graphics and compute queue");

    VkPhysicalDeviceVulkan13Features v13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 supported{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &v13};
    vkGetPhysicalDeviceFeatures2(physical_, &supported);
    std::string missing;
    for (const auto& [supported_feature, name] : {std::pair{v13.synchronization2, "synchronization2"},
                                                  std::pair{v13.dynamicRendering, "dynamicRendering"},
                                                  std::pair{v13.maintenance4, "maintenance4"}}) {
        if (!supported_feature) missing += std::string(missing.empty() ? "" : ", ") + name;
    }
    if (!missing.empty()) {
        throw std::runtime_error(device_name_ + " lacks Vulkan 1.3 features xilight needs: " + missing);
    }
    // maintenance4: glslang's SPIR-V 1.6 declares compute workgroup sizes with LocalSizeId.
    VkPhysicalDeviceVulkan13Features enable13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                              .synchronization2 = VK_TRUE,
                                              .dynamicRendering = VK_TRUE,
                                              .maintenance4 = VK_TRUE};
    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queue{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                        .queueFamilyIndex = queue_family_,
                                        .queueCount = 1,
                                        .pQueuePriorities = &priority};
    const VkDeviceCreateInfo info{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                  .pNext = &enable13,
                                  .queueCreateInfoCount = 1,
                                  .pQueueCreateInfos = &queue,
                                  .enabledExtensionCount = static_cast<std::uint32_t>(options.device_extensions.size()),
                                  .ppEnabledExtensionNames = options.device_extensions.data()};
    check(vkCreateDevice(physical_, &info, nullptr, &device_), "creating the Vulkan device");
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                       .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                       .queueFamilyIndex = queue_family_};
    check(vkCreateCommandPool(device_, &pool, nullptr, &pool_), "creating the command pool");
}

graph::DeviceContext Context::graph_device() const {
    return {.instance = instance_,
            .physical_device = physical_,
            .device = device_,
            .queue_family = queue_family_,
            .debug_utils = debug_utils_,
            .get_instance_proc_addr = vkGetInstanceProcAddr};
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record, std::uint32_t submissions,
                              const std::function<void()>& after_each) const {
    const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                            .commandPool = pool_,
                                            .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                            .commandBufferCount = 1};
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(device_, &alloc, &cmd), "allocating a command buffer");
    VkFence fence = VK_NULL_HANDLE;
    try {
        const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                             .flags = submissions == 1 ? VkCommandBufferUsageFlags{VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT} : 0u};
        check(vkBeginCommandBuffer(cmd, &begin), "beginning a command buffer");
        record(cmd);
        check(vkEndCommandBuffer(cmd), "recording the frame's commands");
        const VkFenceCreateInfo fence_info{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(vkCreateFence(device_, &fence_info, nullptr, &fence), "creating a fence");
        const VkCommandBufferSubmitInfo cmd_info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                                 .commandBuffer = cmd};
        const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                                   .commandBufferInfoCount = 1,
                                   .pCommandBufferInfos = &cmd_info};
        for (std::uint32_t i = 0; i < submissions; ++i) {
            check(vkQueueSubmit2(queue_, 1, &submit, fence), "submitting the frame");
            check(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), "waiting for the frame to finish");
            check(vkResetFences(device_, 1, &fence), "resetting a fence");
            if (after_each) after_each();
        }
    } catch (...) {
        if (fence) vkDestroyFence(device_, fence, nullptr);
        vkFreeCommandBuffers(device_, pool_, 1, &cmd);
        throw;
    }
    vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, pool_, 1, &cmd);
}

std::uint32_t Context::memory_type(std::uint32_t allowed, VkMemoryPropertyFlags properties) const {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(physical_, &props);
    for (std::uint32_t i = 0; i < props.memoryTypeCount; ++i) {
        if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & properties) == properties) return i;
    }
    throw graph::VulkanError("finding a memory type", VK_ERROR_OUT_OF_DEVICE_MEMORY);
}

std::vector<std::string> Context::list_devices() {
    const VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .apiVersion = VK_API_VERSION_1_3};
    const VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, .pApplicationInfo = &app};
    VkInstance instance = VK_NULL_HANDLE;
    check(vkCreateInstance(&info, nullptr, &instance), "creating a Vulkan instance");
    std::vector<std::string> names;
    std::size_t index = 0;
    for (VkPhysicalDevice d : physical_devices(instance)) {
        if (!supports_vulkan_1_3(d)) continue;
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(d, &props);
        names.push_back(std::to_string(index++) + ": " + props.deviceName + " (" + type_name(props.deviceType) + ")");
    }
    vkDestroyInstance(instance, nullptr);
    return names;
}

}  // namespace xilight::gpu
