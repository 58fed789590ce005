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
    if (!options.memory) {
        throw GraphError({"CompileOptions::memory is not set: compile() needs a memory oracle to plan the graph's "
                          "memory (ExecutableGraph passes the device's; tests pass a formula)"});
    }
    // 1. Reject declarations that make no sense, with every reason at once.
    if (auto problems = validate(graph); !problems.empty()) throw GraphError(std::move(problems));
    CompiledPlan plan;
    // 2. Drop passes whose results nobody needs; a frame with nothing left is a mistake.
    const std::vector<bool> kept = cull(graph, plan.culled);
    if (plan.culled.size() == graph.passes().size()) {
        std::vector<std::string> problems = {
            graph.passes().empty() ? "the graph has no passes"
                                   : "every pass is culled, so nothing would be recorded: mark a pass with "
                                     "set_side_effects(), or import or export what it writes"};
        for (const CulledPass& c : plan.culled) problems.push_back("culled '" + graph.passes()[c.pass].name + "': " + c.reason);
        throw GraphError(std::move(problems));
    }
    // 3. Order what is left: declaration order, which every dependency respects.
    for (std::uint32_t pass : order_passes(graph, kept)) plan.passes.push_back({pass, {}});
    std::vector<std::uint32_t> order;
    for (const ScheduledPass& p : plan.passes) order.push_back(p.pass);
    // 4. Lifetimes and the usage flags the graph's resources are created with,
    //    then whether the device's formats allow those uses.
    plan.resources = plan_lifetimes(graph, order);
    if (auto problems = check_formats(graph, plan.resources, options.formats); !problems.empty()) {
        throw GraphError(std::move(problems));
    }
    // 5. Memory blocks, shared where lifetimes do not overlap.
    plan.blocks = assign_memory(graph, plan.resources, options);
    // 6. Barriers, batched per pass.
    plan_barriers(graph, plan);
    return plan;
}

std::string undeclared_use(const Graph& graph, const PassDecl& pass, std::uint32_t graph_id, std::uint32_t resource,
                           std::uint32_t version, bool is_image) {
    const std::string what = resource < graph.resources().size() && graph_id == graph.id()
                                 ? std::string(is_image ? "image '" : "buffer '") + graph.resources()[resource].name() + "'"
                                 : std::string(is_image ? "image" : "buffer") + " #" + std::to_string(resource);
    if (graph_id != graph.id()) {
        return "pass '" + pass.name + "' records with a handle from another graph (" + what + ")";
    }
    // A handle made by hand with another type's index: name what it points at, not "buffer 'an image'".
    if (resource < graph.resources().size() && graph.resources()[resource].is_image != is_image) {
        return "pass '" + pass.name + "' records with " + (is_image ? "an image" : "a buffer") + " handle to " +
               (is_image ? "buffer '" : "image '") + graph.resources()[resource].name() + "'";
    }
    bool declared = false;
    for (const Use& use : pass.uses) {
        if (use.resource != resource || use.is_image != is_image) continue;
        declared = true;
        if (use.version == version || use.produces == version) return {};
    }
    if (!declared) return "pass '" + pass.name + "' records with " + what + ", which it did not declare";
    return "pass '" + pass.name + "' records with version " + std::to_string(version) + " of " + what +
           ", which it neither reads nor writes";
}

}  // namespace xilight::graph
