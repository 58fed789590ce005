// The forward lighting pass: every draw lit by the frame's lights, shadowed
// by the technique (from the shadow maps, when the frame has them), with the
// indirect light (gathered from the probes, or constant), over the sky.
#pragma once

#include "render/frame/feature.hpp"
#include "render/frame/scene_drawing.hpp"
#include "render/samplers.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace xilight::render {

// What the forward pass puts on the blackboard, and what a pass that draws
// over it puts in its place.
struct ShadedImage {
    static constexpr const char* blackboard_name = "shaded image";
    graph::ImageHandle radiance;  // radiance_format
    graph::ImageHandle depth;     // the camera's, with the frame's samples per pixel
    // The radiance has the frame's samples too, for a later pass to draw over
    // and resolve; else it is single-sampled, what the frame's output reads.
    bool multisampled = false;
};

// The shaded image's single-sampled radiance: what the frame's output reads.
graph::ImageHandle frame_radiance(const FrameBlackboard& board, const char* reader);

// The single-sampled "radiance" a multisample resolve writes.
graph::ImageHandle create_resolved_radiance(graph::Graph& g, glm::uvec2 size);

struct ForwardPipelines {
    explicit ForwardPipelines(VkDevice device) : owned(device) {}
    PipelineSet owned;
    PassPipeline forward;  // set 0 the graph's, set 1 the draw's material
    VkPipeline blend = VK_NULL_HANDLE;  // forward's layout, alpha-blended, no depth writes; scenes with BLEND only
};

class ForwardShading final : public FeatureWithPipelines<ForwardPipelines> {
public:
    // `hemisphere`: seed's sample directions. `resolves`: this pass is the
    // last to draw into the radiance, so with multisampling it resolves it.
    ForwardShading(const RenderSettings& settings, std::optional<graph::ImportedBuffer> hemisphere,
                   const FrameSamplers& samplers, const SceneDrawing& drawing, bool resolves)
        : size_(settings.size), msaa_(settings.msaa), sky_(settings.sky), hemisphere_(std::move(hemisphere)),
          samplers_(samplers), drawing_(drawing), resolves_(resolves) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override;
    void create_pipelines(const PipelineInputs& in) override;
    const char* name() const override { return "forward_shading"; }

private:
    glm::uvec2 size_;
    std::uint32_t msaa_;
    glm::vec3 sky_;
    std::optional<graph::ImportedBuffer> hemisphere_;
    FrameSamplers samplers_;
    const SceneDrawing& drawing_;
    bool resolves_;
    bool shadowed_ = false, probes_ = false;  // what the frame gave it: its shader variant
    graph::PassHandle pass_;
};

}  // namespace xilight::render
