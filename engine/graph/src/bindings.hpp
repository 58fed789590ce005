// Internal: the descriptor-set layout bindings of one pass (what
// Graph::set_layout_bindings gives for it), for the executor, which has the
// pass itself: looking every pass up by name made building the sets of all
// passes quadratic in the passes.
#pragma once

#include "xilight/graph/graph.hpp"

#include <vector>

namespace xilight::graph::detail {

std::vector<VkDescriptorSetLayoutBinding> layout_bindings(const PassDecl& pass);

}  // namespace xilight::graph::detail
