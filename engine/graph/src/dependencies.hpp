// Internal: who produces each resource version, and the ordering edges
// between passes that follow from the declared uses. Built once per compile,
// in flat tables (no container per resource or per pass), linear in the uses.
#pragma once

#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <span>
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
    // Read-after-write and write-after-write (data when the later use keeps
    // the old contents), and write-after-read.
    std::vector<Edge> edges;

    // The pass that made `version` of `resource` (invalid for version 0 and
    // for versions nobody made).
    std::uint32_t producer(std::uint32_t resource, std::uint32_t version) const {
        return producers[first_version[resource] + version];
    }
    // The edges that end at `pass` (edges are made pass by pass, so they are contiguous).
    std::span<const Edge> incoming(std::uint32_t pass) const {
        return {edges.data() + incoming_first[pass], edges.data() + incoming_first[pass + 1]};
    }

    std::vector<std::size_t> first_version;  // per resource: where its versions start in `producers`
    std::vector<std::uint32_t> producers;
    std::vector<std::size_t> incoming_first;  // per pass (and one past the last): where its edges start
};

// Uses that name no resource of the graph (or one of the wrong type) are
// left out; validate() reports them.
Dependencies dependencies(const Graph& graph);

std::string describe(const Graph& graph, std::uint32_t resource);  // "image 'name'"

// Does the use name a resource of this graph, of its type?
bool names_a_resource(const Graph& graph, const Use& use);

}  // namespace xilight::graph::detail
