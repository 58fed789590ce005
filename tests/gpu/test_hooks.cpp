// The hooks an engine plugs into: the graph loads every Vulkan function
// through DeviceContext::get_instance_proc_addr, passes the engine's
// VkAllocationCallbacks to every object it creates, takes device memory from
// the engine's MemoryAllocator, and gives every object a debug name. A
// vkGetInstanceProcAddr of the test's own records what the graph does.
#include "support.hpp"

#include "xilight/graph/allocator.hpp"
#include "xilight/graph/graph.hpp"

#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <string>

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

// What the graph created and named, through the functions it was given.
struct Spy {
    PFN_vkGetInstanceProcAddr real = nullptr;
    std::map<std::string, PFN_vkVoidFunction> originals;  // the real functions behind the wrappers
    std::map<std::uint64_t, std::string> created;          // handle -> the function that made it
    std::map<std::uint64_t, std::string> names;
    const VkAllocationCallbacks* callbacks = nullptr;       // what every creation must be given
    int without_callbacks = 0;
};
Spy* spy = nullptr;  // the wrappers are plain functions

template <typename Pfn>
Pfn original(const char* name) {
    return reinterpret_cast<Pfn>(spy->originals.at(name));
}

void created(const char* by, std::uint64_t handle, const VkAllocationCallbacks* callbacks) {
    spy->created[handle] = by;
    if (callbacks != spy->callbacks) ++spy->without_callbacks;
}

#define SPY_CREATE(Name, Info, Handle)                                                                          \
    VKAPI_ATTR VkResult VKAPI_CALL spy_##Name(VkDevice d, const Info* info, const VkAllocationCallbacks* a,    \
                                              Handle* out) {                                                   \
        const VkResult r = original<PFN_##Name>(#Name)(d, info, a, out);                                     \
        if (r == VK_SUCCESS) created(#Name, reinterpret_cast<std::uint64_t>(*out), a);                        \
        return r;                                                                                              \
    }
SPY_CREATE(vkCreateImage, VkImageCreateInfo, VkImage)
SPY_CREATE(vkCreateImageView, VkImageViewCreateInfo, VkImageView)
SPY_CREATE(vkCreateBuffer, VkBufferCreateInfo, VkBuffer)
SPY_CREATE(vkAllocateMemory, VkMemoryAllocateInfo, VkDeviceMemory)
SPY_CREATE(vkCreateQueryPool, VkQueryPoolCreateInfo, VkQueryPool)
SPY_CREATE(vkCreateDescriptorSetLayout, VkDescriptorSetLayoutCreateInfo, VkDescriptorSetLayout)
SPY_CREATE(vkCreateDescriptorPool, VkDescriptorPoolCreateInfo, VkDescriptorPool)
#undef SPY_CREATE

VKAPI_ATTR VkResult VKAPI_CALL spy_vkAllocateDescriptorSets(VkDevice d, const VkDescriptorSetAllocateInfo* info,
                                                            VkDescriptorSet* sets) {
    const VkResult r = original<PFN_vkAllocateDescriptorSets>("vkAllocateDescriptorSets")(d, info, sets);
    for (std::uint32_t i = 0; r == VK_SUCCESS && i < info->descriptorSetCount; ++i) {
        spy->created[reinterpret_cast<std::uint64_t>(sets[i])] = "vkAllocateDescriptorSets";  // freed with the pool
    }
    return r;
}

VKAPI_ATTR VkResult VKAPI_CALL spy_vkSetDebugUtilsObjectNameEXT(VkDevice d, const VkDebugUtilsObjectNameInfoEXT* info) {
    spy->names[info->objectHandle] = info->pObjectName;
    return original<PFN_vkSetDebugUtilsObjectNameEXT>("vkSetDebugUtilsObjectNameEXT")(d, info);
}

PFN_vkVoidFunction wrap(const char* name, PFN_vkVoidFunction real) {
    static const std::map<std::string, PFN_vkVoidFunction> wrappers = {
#define SPY_ENTRY(Name) {#Name, reinterpret_cast<PFN_vkVoidFunction>(&spy_##Name)},
        SPY_ENTRY(vkCreateImage) SPY_ENTRY(vkCreateImageView) SPY_ENTRY(vkCreateBuffer) SPY_ENTRY(vkAllocateMemory)
        SPY_ENTRY(vkCreateQueryPool) SPY_ENTRY(vkCreateDescriptorSetLayout) SPY_ENTRY(vkCreateDescriptorPool)
        SPY_ENTRY(vkAllocateDescriptorSets) SPY_ENTRY(vkSetDebugUtilsObjectNameEXT)
#undef SPY_ENTRY
    };
    const auto it = wrappers.find(name);
    if (it == wrappers.end() || !real) return real;
    spy->originals[name] = real;
    return it->second;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL spy_vkGetDeviceProcAddr(VkDevice device, const char* name) {
    return wrap(name, original<PFN_vkGetDeviceProcAddr>("vkGetDeviceProcAddr")(device, name));
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL spy_vkGetInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        spy->originals[name] = spy->real(instance, name);
        return reinterpret_cast<PFN_vkVoidFunction>(&spy_vkGetDeviceProcAddr);
    }
    return wrap(name, spy->real(instance, name));
}

// Host allocations counted, so that every one the driver made with the
// graph's objects is seen to be given back.
struct HostMemory {
    int live = 0, total = 0;
    static void* allocate(void* self, std::size_t size, std::size_t alignment, VkSystemAllocationScope) {
        auto* m = static_cast<HostMemory*>(self);
        ++m->live;
        ++m->total;
        return std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
    }
    static void* reallocate(void*, void*, std::size_t, std::size_t, VkSystemAllocationScope) {
        return nullptr;  // Vulkan objects of the graph are never reallocated; failing says so
    }
    static void release(void* self, void* memory) {
        if (!memory) return;
        --static_cast<HostMemory*>(self)->live;
        std::free(memory);
    }
};

// The engine's allocator, counting: the default one underneath.
class CountingAllocator final : public MemoryAllocator {
public:
    explicit CountingAllocator(std::unique_ptr<MemoryAllocator> inner) : inner_(std::move(inner)) {}
    Allocation allocate(const AllocationRequest& request) override {
        ++live;
        requests.push_back(request.name);
        return inner_->allocate(request);
    }
    void free(const Allocation& allocation) override {
        --live;
        inner_->free(allocation);
    }
    int live = 0;
    std::vector<std::string> requests;

private:
    std::unique_ptr<MemoryAllocator> inner_;
};

TEST_F(GraphGpuTest, EveryObjectIsMadeThroughTheHooksWithTheCallbacksAndADebugName) {
    Spy recorder;
    spy = &recorder;
    HostMemory host_memory;
    const VkAllocationCallbacks callbacks{.pUserData = &host_memory,
                                          .pfnAllocation = &HostMemory::allocate,
                                          .pfnReallocation = &HostMemory::reallocate,
                                          .pfnFree = &HostMemory::release};
    recorder.callbacks = &callbacks;
    DeviceContext device = graph_device();
    recorder.real = device.get_instance_proc_addr;
    device.get_instance_proc_addr = &spy_vkGetInstanceProcAddr;
    device.allocation_callbacks = &callbacks;
    const VulkanFunctions vk = VulkanFunctions::load(&spy_vkGetInstanceProcAddr, device.instance, device.device, false);
    CountingAllocator allocator(make_device_allocator(vk, device.physical_device, device.device, &callbacks));
    device.allocator = &allocator;

    Graph g;  // one of everything the graph makes
    ImageHandle layers = g.create_image({.name = "layers", .format = VK_FORMAT_R32_SFLOAT, .extent = {8, 8},
                                         .array_layers = 2});
    ImageHandle lit = g.create_persistent_image({"lit", VK_FORMAT_R32_SFLOAT, {8, 8}});
    const ImageHandle previous = g.history(lit);
    BufferHandle uniforms = g.create_buffer({.name = "uniforms", .size = 64, .host = HostAccess::write});
    BufferHandle values = g.create_buffer({"values", 256});
    g.add_pass("shade", PassKind::compute, [&](PassBuilder& b) {
        b.read(uniforms, Usage::uniform_read_compute, {.binding = 0});
        b.read(previous, Usage::storage_read_compute, {.binding = 1});
        lit = b.write(lit, Usage::storage_write_compute, {.binding = 2});
        layers = b.write(layers, Usage::storage_write_compute, {.range = Subresources::layer(1), .binding = 3});
        values = b.write(values, Usage::storage_write_compute, {.binding = 4});
        b.set_side_effects();
    }, [](const PassContext&) {});
    {
        ExecutableGraph executable(device, std::move(g), {.frames_in_flight = 2, .timestamps = true});
        for (int frame = 0; frame < 2; ++frame) context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        EXPECT_EQ(allocator.live, static_cast<int>(allocator.requests.size()));
        // Two copies of the persistent block, one per frame in flight of the others.
        EXPECT_EQ(allocator.requests.size(), 2u + 2u * (executable.plan().blocks.size() - 1));
    }
    EXPECT_EQ(allocator.live, 0) << "every allocation is given back";
    EXPECT_EQ(recorder.without_callbacks, 0) << "every object is made with the engine's VkAllocationCallbacks";
    EXPECT_GT(host_memory.total, 0) << "the driver used them";
    EXPECT_EQ(host_memory.live, 0) << "and every host allocation made with them was freed with them";
    std::set<std::string> kinds;
    for (const auto& [handle, by] : recorder.created) kinds.insert(by);
    EXPECT_EQ(kinds, (std::set<std::string>{"vkAllocateDescriptorSets", "vkAllocateMemory", "vkCreateBuffer",
                                            "vkCreateDescriptorPool", "vkCreateDescriptorSetLayout", "vkCreateImage",
                                            "vkCreateImageView", "vkCreateQueryPool"}));
    if (!device.debug_utils) GTEST_SKIP() << "no VK_EXT_debug_utils: nothing is named";
    for (const auto& [handle, by] : recorder.created) {
        EXPECT_EQ(recorder.names.count(handle), 1u) << "an object made by " << by << " has no debug name";
    }
    std::set<std::string> names;
    for (const auto& [handle, name] : recorder.names) names.insert(name);
    for (const char* expected : {"lit [copy 1]", "layers [frame 0]", "uniforms [frame 1]", "pass 'shade' [frame 1]",
                                 "xilight graph timestamps [frame 0]"}) {
        EXPECT_EQ(names.count(expected), 1u) << "no object is named '" << expected << "'";
    }
    spy = nullptr;
}

}  // namespace
}  // namespace xilight::gpu_tests
