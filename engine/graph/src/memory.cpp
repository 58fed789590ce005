// Compile step 5: give every resource the graph makes a memory block,
// letting transients whose lifetimes do not overlap share one (aliasing).
// Persistent resources, exports and host-written buffers get blocks of their
// own; a persistent resource's history shares its resource's block (the
// executor makes two copies of it).
#include "xilight/graph/plan.hpp"

#include <algorithm>
#include <map>

namespace xilight::graph {
namespace {

// The lifetimes a block's occupants have, as disjoint intervals ordered by start.
using Intervals = std::map<std::uint32_t, std::uint32_t>;  // first use -> last use

bool fits(const Intervals& taken, const ResourcePlan& plan) {
    auto next = taken.lower_bound(plan.first_use);
    if (next != taken.end() && next->first <= plan.last_use) return false;
    if (next == taken.begin()) return true;
    return std::prev(next)->second < plan.first_use;
}

bool may_alias(const ResourceDecl& r) {
    return r.lifetime == Lifetime::transient && !r.exported && !(!r.is_image && r.buffer.host == HostAccess::write);
}

}  // namespace

std::vector<MemoryBlock> assign_memory(const Graph& graph, std::vector<ResourcePlan>& resources,
                                       const CompileOptions& options) {
    if (!options.memory) {
        throw GraphError({"CompileOptions::memory is not set: compile() needs a memory oracle to plan the graph's "
                          "memory (ExecutableGraph passes the device's; tests pass a formula)"});
    }
    const auto& decls = graph.resources();
    std::vector<std::uint32_t> made;
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (decls[r].imported() || decls[r].lifetime == Lifetime::history || !resources[r].used) continue;
        resources[r].memory = options.memory(decls[r], resources[r].image_usage, resources[r].buffer_usage);
        made.push_back(r);
    }
    // Largest first, so that smaller resources fit into blocks already sized.
    std::stable_sort(made.begin(), made.end(), [&](std::uint32_t a, std::uint32_t b) {
        return resources[a].memory.size > resources[b].memory.size;
    });
    std::vector<MemoryBlock> blocks;
    std::vector<Intervals> taken;
    std::vector<bool> shared;  // blocks open to aliasing
    for (std::uint32_t r : made) {
        ResourcePlan& plan = resources[r];
        std::uint32_t best = invalid_index;
        VkDeviceSize best_growth = 0;
        const bool alias = options.alias_memory && may_alias(decls[r]);
        for (std::uint32_t b = 0; alias && b < blocks.size(); ++b) {
            if (!shared[b] || decls[blocks[b].resources.front()].is_image != decls[r].is_image) continue;
            if ((blocks[b].memory_type_bits & plan.memory.memory_type_bits) == 0 || !fits(taken[b], plan)) continue;
            const VkDeviceSize growth = plan.memory.size > blocks[b].size ? plan.memory.size - blocks[b].size : 0;
            if (best == invalid_index || growth < best_growth) {
                best = b;
                best_growth = growth;
            }
        }
        if (best == invalid_index) {
            best = static_cast<std::uint32_t>(blocks.size());
            blocks.push_back({.host_visible = !decls[r].is_image && decls[r].buffer.host == HostAccess::write});
            taken.emplace_back();
            shared.push_back(alias);
        }
        MemoryBlock& block = blocks[best];
        block.size = std::max(block.size, plan.memory.size);
        block.alignment = std::max(block.alignment, plan.memory.alignment);
        block.memory_type_bits &= plan.memory.memory_type_bits;
        block.resources.push_back(r);
        taken[best].emplace(plan.first_use, plan.last_use);
        plan.block = best;
    }
    for (MemoryBlock& block : blocks) {
        std::sort(block.resources.begin(), block.resources.end(), [&](std::uint32_t a, std::uint32_t b) {
            return resources[a].first_use < resources[b].first_use;
        });
    }
    return blocks;
}

}  // namespace xilight::graph
