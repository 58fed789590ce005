#include "dependencies.hpp"

namespace xilight::graph::detail {

std::vector<std::vector<std::uint32_t>> producers(const Graph& graph) {
    std::vector<std::vector<std::uint32_t>> result(graph.resources().size());
    for (std::size_t r = 0; r < result.size(); ++r) result[r].assign(graph.resources()[r].versions, invalid_index);
    for (std::uint32_t p = 0; p < graph.passes().size(); ++p) {
        for (const Use& use : graph.passes()[p].uses) {
            if (use.produces != invalid_index && use.resource < result.size()) {
                result[use.resource][use.produces] = p;
            }
        }
    }
    return result;
}

std::vector<Edge> dependency_edges(const Graph& graph) {
    const auto made_by = producers(graph);
    const auto& passes = graph.passes();
    // readers[resource][version]: passes that read that version without writing it.
    std::vector<std::vector<std::vector<std::uint32_t>>> readers(made_by.size());
    for (std::size_t r = 0; r < made_by.size(); ++r) readers[r].resize(made_by[r].size());
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            if (use.produces == invalid_index && use.resource < made_by.size() &&
                use.version < made_by[use.resource].size()) {
                readers[use.resource][use.version].push_back(p);
            }
        }
    }
    std::vector<Edge> edges;
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            if (use.resource >= made_by.size() || use.version >= made_by[use.resource].size()) continue;
            const std::uint32_t producer = made_by[use.resource][use.version];
            if (producer != invalid_index && producer != p) {
                edges.push_back({producer, p, use.resource, use.reads_previous()});
            }
            if (use.produces == invalid_index) continue;
            // Write-after-read: whoever reads the version this use overwrites runs first.
            for (std::uint32_t reader : readers[use.resource][use.version]) {
                if (reader != p) edges.push_back({reader, p, use.resource, false});
            }
        }
    }
    return edges;
}

std::string describe(const Graph& graph, std::uint32_t resource) {
    if (resource >= graph.resources().size()) return "resource #" + std::to_string(resource) + " (no such resource)";
    const ResourceDecl& r = graph.resources()[resource];
    return std::string(r.is_image ? "image '" : "buffer '") + r.name() + "'";
}

}  // namespace xilight::graph::detail
