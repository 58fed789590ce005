// Internal: who produces each resource version, and the ordering edges
// between passes that follow from the declared uses. Built once per compile.
#pragma once

#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace xilight::graph::detail {

struct Edge {
    std::uint32_t from = invalid_index;  // must run before `to` (declared before it, in a valid graph)
    std::uint32_t to = invalid_index;
    std::uint32_t resource = invalid_index;
    bool data = false;  // `to` needs what `from` wrote (not only an ordering constraint)
};

struct Dependencies {
    // producers[resource][version] = the pass that made that version (invalid
    // for version 0 and for versions nobody made).
    std::vector<std::vector<std::uint32_t>> producers;
    // Read-after-write and write-after-write (data when the later use keeps
    // the old contents), and write-after-read.
    std::vector<Edge> edges;
    // incoming[pass]: indices into `edges` of the edges that end at the pass.
    std::vector<std::vector<std::uint32_t>> incoming;
};

// Uses that name no resource of the graph (or one of the wrong type) are
// left out; validate() reports them.
Dependencies dependencies(const Graph& graph);

std::string describe(const Graph& graph, std::uint32_t resource);  // "image 'name'"

// Does the use name a resource of this graph, of its type?
bool names_a_resource(const Graph& graph, const Use& use);

}  // namespace xilight::graph::detail
