// compile(): the steps of plan.hpp in order.
#include "xilight/graph/plan.hpp"

namespace xilight::graph {
namespace {

std::string join(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
    return text;
}

}  // namespace

GraphError::GraphError(std::vector<std::string> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

VkDeviceSize CompiledPlan::transient_bytes() const {
    VkDeviceSize total = 0;
    for (const MemoryBlock& block : blocks) total += block.size;
    return total;
}

CompiledPlan compile(const Graph& graph, const CompileOptions& options) {
    // 1. Reject declarations that make no sense, with every reason at once.
    if (auto problems = validate(graph); !problems.empty()) throw GraphError(std::move(problems));
    CompiledPlan plan;
    // 2. Drop passes whose results nobody needs.
    const std::vector<bool> kept = cull(graph, plan.culled);
    // 3. Order what is left: declaration order wherever the dependencies allow.
    for (std::uint32_t pass : order_passes(graph, kept)) plan.passes.push_back({pass, {}});
    std::vector<std::uint32_t> order;
    for (const ScheduledPass& p : plan.passes) order.push_back(p.pass);
    // 4. Lifetimes and the usage flags transients are created with.
    plan.resources = plan_lifetimes(graph, order);
    // 5. Memory blocks, shared where lifetimes do not overlap.
    plan.blocks = assign_memory(graph, plan.resources, options);
    // 6. Barriers, batched per pass.
    plan_barriers(graph, plan);
    return plan;
}

}  // namespace xilight::graph
