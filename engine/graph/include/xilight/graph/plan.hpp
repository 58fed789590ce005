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

// Thrown by compile(); what() lists every problem, one per line, each naming
// the pass and the resource.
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

// How much memory a transient needs with the given usage. The executor asks
// the device; tests pass a formula.
using MemoryOracle = std::function<MemoryRequirements(const ResourceDecl&, VkImageUsageFlags,
                                                      VkBufferUsageFlags)>;

struct CompileOptions {
    bool alias_memory = true;  // let transients with disjoint lifetimes share memory
    MemoryOracle memory;       // required for allocation decisions
};

struct ImageBarrier {
    std::uint32_t resource = invalid_index;
    ResourceState src;  // src.layout is the old layout
    ResourceState dst;  // dst.layout is the new layout
};

struct BufferBarrier {
    std::uint32_t resource = invalid_index;
    ResourceState src;
    ResourceState dst;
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
    MemoryRequirements memory;      // transients only
    std::uint32_t block = invalid_index;  // memory block; invalid for imports and unused
};

// One device allocation shared by the transients listed, in order of first use.
struct MemoryBlock {
    VkDeviceSize size = 0;
    VkDeviceSize alignment = 1;
    std::uint32_t memory_type_bits = ~0u;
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
std::vector<MemoryBlock> assign_memory(const Graph& graph, std::vector<ResourcePlan>& resources,
                                       const CompileOptions& options);
void plan_barriers(const Graph& graph, CompiledPlan& plan);

CompiledPlan compile(const Graph& graph, const CompileOptions& options);

}  // namespace xilight::graph
