// The probes' state when it must outlive the frame graph: in the viewer the
// light converges over frames, and a new window size or a capture recompiles
// the graph, which must not start the probes again from nothing. So the
// irradiance atlas and the update status belong to the renderer, and every
// graph imports them with their state tracked (graph::TrackedState): the graph
// that clears them at the start and each frame graph after it take the state
// the last one left.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/image.hpp"
#include "xilight/graph/graph.hpp"

namespace xilight::render {

class ProbeState {
public:
    // Zeroes both once, by a one-pass graph.
    ProbeState(const gpu::Context& context, VkExtent2D atlas, VkFormat format, VkDeviceSize status_bytes);

    graph::ImageHandle import_irradiance(graph::Graph& g);
    graph::BufferHandle import_status(graph::Graph& g);

private:
    gpu::Image irradiance_;
    gpu::Buffer status_;
    graph::TrackedState irradiance_state_, status_state_;
};

}  // namespace xilight::render
