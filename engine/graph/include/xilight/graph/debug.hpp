// Looking inside a compiled graph: Graphviz and a text dump of the barriers.
#pragma once

#include "xilight/graph/plan.hpp"

#include <string>

namespace xilight::graph {

// Passes as boxes, resource versions as ellipses, culled passes greyed,
// barriers as edge labels. Render with `dot -Tsvg`.
std::string to_dot(const Graph& graph, const CompiledPlan& plan);

// One line per barrier, grouped by pass, stable enough to compare in tests:
//   pass 'combine' (compute)
//     image 'shadow' ATTACHMENT_OPTIMAL -> READ_ONLY_OPTIMAL | src LATE_FRAGMENT_TESTS ...
// A barrier over part of an image names it ("image 'cube' [layer 2]"); one
// whose source is the state a previous execution left reads "src tracked".
std::string barrier_plan_text(const Graph& graph, const CompiledPlan& plan);

std::string stage_names(VkPipelineStageFlags2 stages);
std::string access_names(VkAccessFlags2 access);
std::string layout_name(VkImageLayout layout);
std::string format_name(VkFormat format);

}  // namespace xilight::graph
