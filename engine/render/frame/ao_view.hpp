// The ambient-occlusion view (--show ao): in place of the lit image, how
// open each visible surface is, from the camera's depth alone
// (shaders/ao_view.frag), over a hemisphere of seed's radius r. A debug
// view of the geometry the light works with: corners, contacts and thin
// gaps are dark, open surfaces white.
#pragma once

#include "render/frame/feature.hpp"
#include "render/samplers.hpp"

#include <glm/glm.hpp>

namespace xilight::render {

struct AoViewPipelines {
    explicit AoViewPipelines(VkDevice device) : owned(device) {}
    PipelineSet owned;
    PassPipeline view;  // a full-screen triangle, no vertex buffer, no depth attachment
};

class AoView final : public FeatureWithPipelines<AoViewPipelines> {
public:
    // `resolves`: the last pass that draws into the radiance (DebugViewInputs).
    AoView(const RenderSettings& settings, const FrameSamplers& samplers, bool resolves)
        : size_(settings.size), msaa_(settings.msaa), samplers_(samplers), resolves_(resolves) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override;
    void create_pipelines(const PipelineInputs& in) override;
    const char* name() const override { return "ao_view"; }

private:
    glm::uvec2 size_;
    std::uint32_t msaa_;
    FrameSamplers samplers_;
    bool resolves_;
    graph::PassHandle pass_;
};

}  // namespace xilight::render
