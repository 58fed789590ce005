// Internal: who produces each resource version, and the ordering edges
// between passes that follow from the declared uses.
#pragma once

#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace xilight::graph::detail {

struct Edge {
    std::uint32_t from = invalid_index;  // must run before `to`
    std::uint32_t to = invalid_index;
    std::uint32_t resource = invalid_index;
    bool data = false;  // `to` reads what `from` wrote (not only an ordering constraint)
};

// producers[resource][version] = the pass that made that version (invalid for
// version 0 and for versions nobody made).
std::vector<std::vector<std::uint32_t>> producers(const Graph& graph);

// Edges between passes: read-after-write and write-after-write (data when the
// later use reads the old contents), and write-after-read.
std::vector<Edge> dependency_edges(const Graph& graph);

std::string describe(const Graph& graph, std::uint32_t resource);  // "image 'name'"

}  // namespace xilight::graph::detail
