// Compile step 3: an execution order that respects every dependency and,
// where several passes are ready, keeps the order they were declared in.
#include "dependencies.hpp"
#include "xilight/graph/plan.hpp"

#include <functional>
#include <queue>

namespace xilight::graph {

std::vector<std::uint32_t> order_passes(const Graph& graph, const std::vector<bool>& kept) {
    const auto& passes = graph.passes();
    std::vector<std::vector<std::uint32_t>> successors(passes.size());
    std::vector<std::uint32_t> waiting(passes.size(), 0);
    for (const detail::Edge& e : detail::dependency_edges(graph)) {
        if (!kept[e.from] || !kept[e.to]) continue;
        successors[e.from].push_back(e.to);
        ++waiting[e.to];
    }
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> ready;
    std::uint32_t kept_count = 0;
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        if (!kept[p]) continue;
        ++kept_count;
        if (waiting[p] == 0) ready.push(p);
    }
    std::vector<std::uint32_t> order;
    while (!ready.empty()) {
        const std::uint32_t p = ready.top();
        ready.pop();
        order.push_back(p);
        for (std::uint32_t next : successors[p])
            if (--waiting[next] == 0) ready.push(next);
    }
    if (order.size() != kept_count) throw GraphError({"the kept passes depend on each other in a cycle"});
    return order;
}

}  // namespace xilight::graph
