// Compile step 3: the execution order. Every dependency runs from a pass to
// one declared after it (validate() refuses a version used before it is made
// or after it is overwritten), so the declaration order of the kept passes
// respects them all: no sort is needed, and independent passes run in the
// order they were declared.
#include "xilight/graph/plan.hpp"

namespace xilight::graph {

std::vector<std::uint32_t> order_passes(const Graph& graph, const std::vector<bool>& kept) {
    std::vector<std::uint32_t> order;
    for (std::uint32_t p = 0; p < graph.passes().size(); ++p)
        if (kept[p]) order.push_back(p);
    return order;
}

}  // namespace xilight::graph
