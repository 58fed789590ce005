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
    // The intervals are disjoint, so the last to start ends last: a resource
    // that starts after it fits without a search (the usual case, blocks
    // filling up in execution order).
    if (taken.empty() || taken.rbegin()->second < plan.first_use) return true;
    // ...and one that overlaps the last interval does not fit either.
    if (taken.rbegin()->first <= plan.last_use) return false;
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
    // (size, resource) of what the graph makes, sorted largest first (ties in
    // declaration order) so that smaller resources fit into blocks already
    // sized. Sorting the pairs, not indices into the plans, keeps it in cache.
    std::vector<std::pair<VkDeviceSize, std::uint32_t>> by_size;
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (decls[r].imported() || decls[r].lifetime == Lifetime::history || !resources[r].used) continue;
        resources[r].memory = options.memory(decls[r], resources[r].image_usage, resources[r].buffer_usage);
        by_size.emplace_back(resources[r].memory.size, r);
    }
    auto larger_first = [](const auto& a, const auto& b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
    };
    // Often already in order (resources of one size, declared as they are used): no sort then.
    if (!std::is_sorted(by_size.begin(), by_size.end(), larger_first)) std::sort(by_size.begin(), by_size.end(), larger_first);
    std::vector<MemoryBlock> blocks;
    std::vector<Intervals> taken;
    // The blocks open to aliasing, of images and of buffers: only these are
    // searched, so persistent resources and exports (a block each) cost nothing.
    std::vector<std::uint32_t> shared[2];
    for (const auto& [size, r] : by_size) {
        ResourcePlan& plan = resources[r];
        std::uint32_t best = invalid_index;
        VkDeviceSize best_growth = 0;
        const bool alias = options.alias_memory && may_alias(decls[r]);
        const std::vector<std::uint32_t> none;
        for (std::uint32_t b : alias ? shared[decls[r].is_image] : none) {  // both lvalues: no copy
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
            if (alias) shared[decls[r].is_image].push_back(best);
        }
        MemoryBlock& block = blocks[best];
        block.size = std::max(block.size, plan.memory.size);
        block.alignment = std::max(block.alignment, plan.memory.alignment);
        block.memory_type_bits &= plan.memory.memory_type_bits;
        block.resources.push_back(r);
        taken[best].emplace_hint(taken[best].end(), plan.first_use, plan.last_use);  // O(1) when it goes last
        plan.block = best;
    }
    for (MemoryBlock& block : blocks) {
        auto by_first_use = [&](std::uint32_t a, std::uint32_t b) { return resources[a].first_use < resources[b].first_use; };
        if (!std::is_sorted(block.resources.begin(), block.resources.end(), by_first_use)) {
            std::sort(block.resources.begin(), block.resources.end(), by_first_use);
        }
    }
    return blocks;
}

}  // namespace xilight::graph
