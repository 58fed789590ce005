#include "dependencies.hpp"

namespace xilight::graph::detail {

bool names_a_resource(const Graph& graph, const Use& use) {
    return use.resource < graph.resources().size() && graph.resources()[use.resource].is_image == use.is_image;
}

Dependencies dependencies(const Graph& graph) {
    const auto& passes = graph.passes();
    const auto& resources = graph.resources();
    Dependencies d;
    d.producers.resize(resources.size());
    for (std::size_t r = 0; r < resources.size(); ++r) d.producers[r].assign(resources[r].versions, invalid_index);
    // readers[resource][version]: passes that read that version without writing it.
    std::vector<std::vector<std::vector<std::uint32_t>>> readers(resources.size());
    for (std::size_t r = 0; r < resources.size(); ++r) readers[r].resize(resources[r].versions);
    auto known = [&](const Use& use) {
        return names_a_resource(graph, use) && use.version < resources[use.resource].versions;
    };
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            if (!known(use)) continue;
            if (use.produces != invalid_index) d.producers[use.resource][use.produces] = p;
            else readers[use.resource][use.version].push_back(p);
        }
    }
    d.incoming.resize(passes.size());
    auto add = [&](Edge e) {
        d.incoming[e.to].push_back(static_cast<std::uint32_t>(d.edges.size()));
        d.edges.push_back(e);
    };
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            if (!known(use)) continue;
            const std::uint32_t producer = d.producers[use.resource][use.version];
            if (producer != invalid_index && producer != p) {
                add({producer, p, use.resource, use.keeps_previous(resources[use.resource])});
            }
            if (use.produces == invalid_index) continue;
            // Write-after-read: whoever reads the version this use overwrites runs first.
            for (std::uint32_t reader : readers[use.resource][use.version]) {
                if (reader != p) add({reader, p, use.resource, false});
            }
        }
    }
    return d;
}

std::string describe(const Graph& graph, std::uint32_t resource) {
    if (resource >= graph.resources().size()) return "resource #" + std::to_string(resource) + " (no such resource)";
    const ResourceDecl& r = graph.resources()[resource];
    return std::string(r.is_image ? "image '" : "buffer '") + r.name() + "'";
}

}  // namespace xilight::graph::detail
