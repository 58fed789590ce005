// The compiled form of a Graph: pass order, culling decisions, lifetimes,
// memory aliasing and the barrier plan. Plain data, computed without a GPU.
#pragma once

#include "xilight/graph/graph.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::graph {

// Thrown by compile() and by checked recording; what() lists every problem,
// one per line, each naming the pass and the resource.
class GraphError : public std::runtime_error {
public:
    explicit GraphError(std::vector<std::string> problems);
    const std::vector<std::string>& problems() const { return problems_; }

private:
    std::vector<std::string> problems_;
};

struct MemoryRequirements {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    std::uint32_t memory_type_bits = ~0u;
};

// How much memory a graph-made resource needs with the given usage. The
// executor asks the device; tests pass a formula.
using MemoryOracle = std::function<MemoryRequirements(const ResourceDecl&, VkImageUsageFlags,
                                                      VkBufferUsageFlags)>;
// What a format supports with optimal tiling. The executor asks the device.
using FormatOracle = std::function<VkFormatFeatureFlags2(VkFormat)>;

struct CompileOptions {
    bool alias_memory = true;  // let transients with disjoint lifetimes share memory
    MemoryOracle memory;       // required: compile() throws without it
    FormatOracle formats;      // optional: when set, graph-made images are checked against their uses
};

// A barrier over part of a resource. When `src_tracked` is set, the source
// state is not known when compiling: it is the state the previous execution
// (or another graph) left the resource in, read from its tracked state when
// the pass is recorded (persistent and tracked resources, at their first use).
struct ImageBarrier {
    std::uint32_t resource = invalid_index;
    VkImageSubresourceRange range{};
    ResourceState src;  // src.layout is the old layout
    ResourceState dst;  // dst.layout is the new layout
    bool src_tracked = false;
};

struct BufferBarrier {
    std::uint32_t resource = invalid_index;
    ResourceState src;
    ResourceState dst;
    bool src_tracked = false;
};

// All barriers one vkCmdPipelineBarrier2 issues.
struct BarrierBatch {
    std::vector<ImageBarrier> images;
    std::vector<BufferBarrier> buffers;
    bool empty() const { return images.empty() && buffers.empty(); }
};

struct ScheduledPass {
    std::uint32_t pass = invalid_index;  // index into Graph::passes()
    BarrierBatch before;
};

struct CulledPass {
    std::uint32_t pass = invalid_index;
    std::string reason;
};

struct ResourcePlan {
    bool used = false;              // some kept pass uses it
    std::uint32_t first_use = 0;    // positions in CompiledPlan::passes
    std::uint32_t last_use = 0;
    VkImageUsageFlags image_usage = 0;
    VkBufferUsageFlags buffer_usage = 0;
    MemoryRequirements memory;      // graph-made resources only
    std::uint32_t block = invalid_index;  // memory block; invalid for imports and unused
    // Persistent and tracked resources: the state each subresource is left in
    // (level-major; UNDEFINED layout and NONE stages where the frame does not touch it).
    std::vector<ResourceState> end_states;
};

// One device allocation shared by the resources listed, in order of first use.
struct MemoryBlock {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    std::uint32_t memory_type_bits = ~0u;
    bool host_visible = false;  // host_write buffers
    std::vector<std::uint32_t> resources;
};

struct CompiledPlan {
    std::vector<ScheduledPass> passes;  // in execution order
    std::vector<CulledPass> culled;
    std::vector<ResourcePlan> resources;  // indexed like Graph::resources()
    std::vector<MemoryBlock> blocks;
    BarrierBatch final_barriers;  // after the last pass: imports and exports to their final state

    VkDeviceSize transient_bytes() const;  // sum of block sizes
};

// The compile steps, in order. Each is a function over plain data so that
// tests can run them one by one; compile() runs them all.
std::vector<std::string> validate(const Graph& graph);
std::vector<bool> cull(const Graph& graph, std::vector<CulledPass>& culled);
std::vector<std::uint32_t> order_passes(const Graph& graph, const std::vector<bool>& kept);
std::vector<ResourcePlan> plan_lifetimes(const Graph& graph, const std::vector<std::uint32_t>& order);
std::vector<std::string> check_formats(const Graph& graph, const std::vector<ResourcePlan>& resources,
                                       const FormatOracle& formats);
std::vector<MemoryBlock> assign_memory(const Graph& graph, std::vector<ResourcePlan>& resources,
                                       const CompileOptions& options);
void plan_barriers(const Graph& graph, CompiledPlan& plan);

CompiledPlan compile(const Graph& graph, const CompileOptions& options);

// Checked recording: the problem with a pass using `resource` at `version`
// while recording, or an empty string when the pass declared that use.
std::string undeclared_use(const Graph& graph, const PassDecl& pass, std::uint32_t graph_id, std::uint32_t resource,
                           std::uint32_t version, bool is_image);

}  // namespace xilight::graph
