// The probes drawn over the shaded image as small spheres that their
// irradiance lights (--show probes), depth-tested against the scene.
#pragma once

#include "render/frame/feature.hpp"
#include "render/samplers.hpp"

#include <glm/glm.hpp>

namespace xilight::render {

struct ProbeViewPipelines {
    explicit ProbeViewPipelines(VkDevice device) : owned(device) {}
    PipelineSet owned;
    PassPipeline view;  // no vertex buffer; depth tested, not written
};

class ProbeView final : public FeatureWithPipelines<ProbeViewPipelines> {
public:
    // `resolves`: the last pass that draws into the radiance (DebugViewInputs).
    ProbeView(glm::uvec2 size, const FrameSamplers& samplers, bool resolves)
        : size_(size), samplers_(samplers), resolves_(resolves) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override;
    void create_pipelines(const PipelineInputs& in) override;
    const char* name() const override { return "probe_view"; }

private:
    glm::uvec2 size_;
    FrameSamplers samplers_;
    bool resolves_;
    graph::PassHandle pass_;
};

}  // namespace xilight::render
