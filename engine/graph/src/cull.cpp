// Compile step 2: keep only the passes whose results reach an output.
#include "dependencies.hpp"
#include "xilight/graph/plan.hpp"

namespace xilight::graph {

// A pass is kept when it has side effects, or makes the last version of an
// imported or exported resource, or makes something a kept pass reads.
std::vector<bool> cull(const Graph& graph, std::vector<CulledPass>& culled) {
    const auto& passes = graph.passes();
    const auto& resources = graph.resources();
    std::vector<bool> kept(passes.size(), false);
    std::vector<std::uint32_t> work;
    auto keep = [&](std::uint32_t p) {
        if (p != invalid_index && !kept[p]) {
            kept[p] = true;
            work.push_back(p);
        }
    };
    const auto made_by = detail::producers(graph);
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        if (passes[p].side_effects) keep(p);
    }
    for (std::uint32_t r = 0; r < resources.size(); ++r) {
        if ((resources[r].imported || resources[r].exported) && resources[r].versions > 1) {
            keep(made_by[r][resources[r].versions - 1]);
        }
    }
    const auto edges = detail::dependency_edges(graph);
    while (!work.empty()) {
        const std::uint32_t p = work.back();
        work.pop_back();
        for (const detail::Edge& e : edges)
            if (e.to == p && e.data) keep(e.from);
    }

    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        if (kept[p]) continue;
        std::string outputs;
        for (const Use& use : passes[p].uses) {
            if (use.produces == invalid_index) continue;
            outputs += (outputs.empty() ? "" : ", ") + detail::describe(graph, use.resource) + " v" +
                       std::to_string(use.produces);
        }
        culled.push_back(
            {p, outputs.empty()
                    ? "it writes nothing and is not marked as having side effects"
                    : "no kept pass reads what it writes (" + outputs +
                          "), none of it is the final contents of an imported or exported resource, and it "
                          "is not marked as having side effects"});
    }
    return kept;
}

}  // namespace xilight::graph
