#include "loader.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace consumer {

Vk vk;

namespace {

template <typename Pfn>
void load(Pfn& slot, PFN_vkVoidFunction function, const char* name) {
    if (!function) throw std::runtime_error(std::string("the Vulkan loader has no ") + name);
    slot = reinterpret_cast<Pfn>(function);
}

}  // namespace

bool Vk::open() {
    void* library = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!library) return false;
    vkGetInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(library, "vkGetInstanceProcAddr"));
    if (!vkGetInstanceProcAddr) return false;
#define CONSUMER_LOAD(name) load(name, vkGetInstanceProcAddr(VK_NULL_HANDLE, #name), #name);
    CONSUMER_GLOBAL_FUNCTIONS(CONSUMER_LOAD)
#undef CONSUMER_LOAD
    return true;  // the library stays open for the life of the process
}

void Vk::load_instance(VkInstance instance) {
#define CONSUMER_LOAD(name) load(name, vkGetInstanceProcAddr(instance, #name), #name);
    CONSUMER_INSTANCE_FUNCTIONS(CONSUMER_LOAD)
#undef CONSUMER_LOAD
}

void Vk::load_device(VkDevice device) {
#define CONSUMER_LOAD(name) load(name, vkGetDeviceProcAddr(device, #name), #name);
    CONSUMER_DEVICE_FUNCTIONS(CONSUMER_LOAD)
#undef CONSUMER_LOAD
}

}  // namespace consumer
