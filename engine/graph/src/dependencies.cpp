#include "dependencies.hpp"

namespace xilight::graph::detail {

bool names_a_resource(const Graph& graph, const Use& use) {
    return use.resource < graph.resources().size() && graph.resources()[use.resource].is_image == use.is_image;
}

Dependencies dependencies(const Graph& graph) {
    const auto& passes = graph.passes();
    const auto& resources = graph.resources();
    Dependencies d;
    d.first_version.assign(resources.size() + 1, 0);
    for (std::size_t r = 0; r < resources.size(); ++r) d.first_version[r + 1] = d.first_version[r] + resources[r].versions;
    const std::size_t versions = d.first_version.back();
    d.producers.assign(versions, invalid_index);

    // One walk over the declarations gathers what the rest needs, per use
    // that names a known version, in a compact table the later walks read
    // sequentially: the declarations are large and would not stay in cache.
    struct Ref {
        std::uint32_t pass, resource;
        std::size_t slot;          // of the version read (for writes: overwritten)
        std::uint32_t produces;    // invalid for reads
        bool keeps_previous;
    };
    std::vector<Ref> refs;
    std::vector<std::size_t> reader_first(versions + 1, 0);  // readers of a version: [first[v], first[v + 1])
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            if (!names_a_resource(graph, use)) continue;
            const ResourceDecl& res = resources[use.resource];
            if (use.version >= res.versions) continue;
            const std::size_t slot = d.first_version[use.resource] + use.version;
            refs.push_back({p, use.resource, slot, use.produces, use.keeps_previous(res)});
            if (use.produces != invalid_index) d.producers[d.first_version[use.resource] + use.produces] = p;
            else ++reader_first[slot + 1];
        }
    }
    // The passes that read each version without writing it, grouped by version.
    for (std::size_t v = 0; v < versions; ++v) reader_first[v + 1] += reader_first[v];
    std::vector<std::uint32_t> readers(reader_first.back());
    std::vector<std::size_t> filled(reader_first.begin(), reader_first.end() - 1);
    for (const Ref& ref : refs) {
        if (ref.produces == invalid_index) readers[filled[ref.slot]++] = ref.pass;
    }

    for (const Ref& ref : refs) {
        const std::uint32_t producer = d.producers[ref.slot];
        if (producer != invalid_index && producer != ref.pass) {
            d.edges.push_back({producer, ref.pass, ref.resource, ref.keeps_previous});
        }
        if (ref.produces == invalid_index) continue;
        // Write-after-read: whoever reads the version this use overwrites runs first.
        for (std::size_t i = reader_first[ref.slot]; i < reader_first[ref.slot + 1]; ++i) {
            if (readers[i] != ref.pass) d.edges.push_back({readers[i], ref.pass, ref.resource, false});
        }
    }
    // Edges are made pass by pass, so those ending at a pass are contiguous.
    d.incoming_first.assign(passes.size() + 1, 0);
    for (const Edge& e : d.edges) ++d.incoming_first[e.to + 1];
    for (std::size_t p = 0; p < passes.size(); ++p) d.incoming_first[p + 1] += d.incoming_first[p];
    return d;
}

std::string describe(const Graph& graph, std::uint32_t resource) {
    if (resource >= graph.resources().size()) return "resource #" + std::to_string(resource) + " (no such resource)";
    const ResourceDecl& r = graph.resources()[resource];
    return std::string(r.is_image ? "image '" : "buffer '") + r.name() + "'";
}

}  // namespace xilight::graph::detail
