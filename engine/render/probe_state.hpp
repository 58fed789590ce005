// The probes' state when it must outlive the frame graph: in the viewer the
// light converges over frames, and a new window size or a capture recompiles
// the graph, which must not start the probes again from nothing. So the
// irradiance atlas and the update status belong to the renderer, and every
// graph imports them with their state tracked (graph::TrackedState): the graph
// that clears them at the start and each frame graph after it take the state
// the last one left. A new pose of the scene keeps the irradiance too (restart).
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/image.hpp"
#include "xilight/graph/graph.hpp"

namespace xilight::render {

class ProbeState {
public:
    // Zeroes both once, by a one-pass graph.
    ProbeState(const gpu::Context& context, VkExtent2D atlas, VkFormat format, VkDeviceSize status_bytes);

    // A new pose of the scene: the status is zeroed, so the updates run
    // again, from the irradiance the last pose converged to.
    void restart(const gpu::Context& context);

    // As a graph imports them, their state tracked from graph to graph.
    graph::ImportedImage irradiance();
    graph::ImportedBuffer status();

private:
    // Records a one-pass graph that clears the status, and the irradiance too when `irradiance`.
    void clear(const gpu::Context& context, bool irradiance);

    gpu::Image irradiance_;
    gpu::Buffer status_;
    graph::TrackedState irradiance_state_, status_state_;
};

}  // namespace xilight::render
