// Compile step 5: give every used transient a memory block, letting those
// whose lifetimes do not overlap share one (aliasing).
#include "xilight/graph/plan.hpp"

#include <algorithm>
#include <numeric>

namespace xilight::graph {
namespace {

bool overlaps(const ResourcePlan& a, const ResourcePlan& b) {
    return a.first_use <= b.last_use && b.first_use <= a.last_use;
}

}  // namespace

std::vector<MemoryBlock> assign_memory(const Graph& graph, std::vector<ResourcePlan>& resources,
                                       const CompileOptions& options) {
    std::vector<MemoryBlock> blocks;
    if (!options.memory) return blocks;  // a plan without allocation decisions
    const auto& decls = graph.resources();
    std::vector<std::uint32_t> transients;
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (decls[r].imported || !resources[r].used) continue;
        resources[r].memory = options.memory(decls[r], resources[r].image_usage, resources[r].buffer_usage);
        transients.push_back(r);
    }
    // Largest first, so that smaller resources fit into blocks already sized.
    std::stable_sort(transients.begin(), transients.end(), [&](std::uint32_t a, std::uint32_t b) {
        return resources[a].memory.size > resources[b].memory.size;
    });
    for (std::uint32_t r : transients) {
        ResourcePlan& plan = resources[r];
        std::uint32_t best = invalid_index;
        VkDeviceSize best_growth = 0;
        const bool may_share = options.alias_memory && !decls[r].exported;
        for (std::uint32_t b = 0; may_share && b < blocks.size(); ++b) {
            const MemoryBlock& block = blocks[b];
            const ResourceDecl& first = decls[block.resources.front()];
            if (first.exported || first.is_image != decls[r].is_image) continue;
            if ((block.memory_type_bits & plan.memory.memory_type_bits) == 0) continue;
            const bool disjoint = std::none_of(block.resources.begin(), block.resources.end(),
                                               [&](std::uint32_t o) { return overlaps(resources[o], plan); });
            if (!disjoint) continue;
            const VkDeviceSize growth = plan.memory.size > block.size ? plan.memory.size - block.size : 0;
            if (best == invalid_index || growth < best_growth) {
                best = b;
                best_growth = growth;
            }
        }
        if (best == invalid_index) {
            best = static_cast<std::uint32_t>(blocks.size());
            blocks.push_back({});
        }
        MemoryBlock& block = blocks[best];
        block.size = std::max(block.size, plan.memory.size);
        block.alignment = std::max(block.alignment, plan.memory.alignment);
        block.memory_type_bits &= plan.memory.memory_type_bits;
        block.resources.push_back(r);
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
