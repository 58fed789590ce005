// Compile step 4: when each resource is first and last used, and the Vulkan
// usage flags its uses add up to.
#include "xilight/graph/plan.hpp"

namespace xilight::graph {

std::vector<ResourcePlan> plan_lifetimes(const Graph& graph, const std::vector<std::uint32_t>& order) {
    std::vector<ResourcePlan> plans(graph.resources().size());
    for (std::uint32_t position = 0; position < order.size(); ++position) {
        for (const Use& use : graph.passes()[order[position]].uses) {
            ResourcePlan& plan = plans[use.resource];
            if (!plan.used) plan.first_use = position;
            plan.used = true;
            plan.last_use = position;
            const UsageInfo& info = usage_info(use.usage);
            plan.image_usage |= info.image_usage;
            plan.buffer_usage |= info.buffer_usage;
        }
    }
    // An export is read after the graph: it lives to the end.
    for (std::uint32_t r = 0; r < plans.size(); ++r) {
        const ResourceDecl& res = graph.resources()[r];
        if (!plans[r].used) continue;
        if (res.exported || res.imported) plans[r].last_use = static_cast<std::uint32_t>(order.size());
        if (res.exported) {
            plans[r].image_usage |= usage_info(res.export_usage).image_usage;
            plans[r].buffer_usage |= usage_info(res.export_usage).buffer_usage;
        }
    }
    return plans;
}

}  // namespace xilight::graph
