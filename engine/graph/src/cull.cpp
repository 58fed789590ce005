// Compile step 2: keep only the passes whose results reach an output.
#include "dependencies.hpp"
#include "xilight/graph/plan.hpp"

namespace xilight::graph {
namespace {

// Results that outlive the execution: the last version of an import, an
// export, or a persistent resource (the next execution starts from it).
bool is_output(const ResourceDecl& r) {
    return r.imported() || r.exported || r.lifetime == Lifetime::persistent;
}

}  // namespace

// A pass is kept when it has side effects, or makes the last version of an
// output, or makes something a kept pass needs.
std::vector<bool> cull(const Graph& graph, std::vector<CulledPass>& culled) {
    const auto& passes = graph.passes();
    const auto& resources = graph.resources();
    const detail::Dependencies deps = detail::dependencies(graph);
    std::vector<bool> kept(passes.size(), false);
    std::vector<std::uint32_t> work;
    auto keep = [&](std::uint32_t p) {
        if (p != invalid_index && !kept[p]) {
            kept[p] = true;
            work.push_back(p);
        }
    };
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        if (passes[p].side_effects) keep(p);
    }
    for (std::uint32_t r = 0; r < resources.size(); ++r) {
        if (is_output(resources[r]) && resources[r].versions > 1) keep(deps.producer(r, resources[r].versions - 1));
    }
    while (!work.empty()) {
        const std::uint32_t p = work.back();
        work.pop_back();
        for (const detail::Edge& e : deps.incoming(p))
            if (e.data) keep(e.from);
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
                          "), none of it is the final contents of an imported, exported or persistent resource, "
                          "and it is not marked as having side effects"});
    }
    return kept;
}

}  // namespace xilight::graph
