// The thesis's two depth-only shadow maps of each light (front faces culled,
// back faces culled) and their combination into one texture
// (shaders/combine.comp), which the forward pass and the probes' direct light
// sample. One array holds every light's layers (its map, cube faces or
// cascades: light_view.hpp).
#pragma once

#include "render/frame/feature.hpp"
#include "render/frame/scene_drawing.hpp"
#include "render/light_view.hpp"
#include "render/samplers.hpp"

#include <vector>

namespace xilight::render {

// What the shadow maps put on the blackboard.
struct ShadowTexture {
    static constexpr const char* blackboard_name = "combined shadow texture";
    graph::ImageHandle combined;  // combined_shadow_format, one layer per light view layer
};

struct ShadowMapPipelines {
    explicit ShadowMapPipelines(VkDevice device) : owned(device) {}
    PipelineSet owned;
    PassPipeline shadow;         // cull mode is dynamic
    PassPipeline shadow_masked;  // MASK materials: set 1 their material; the shadow pass's set layout
    PassPipeline combine;
};

class ShadowMaps final : public FeatureWithPipelines<ShadowMapPipelines> {
public:
    // `views`: only those with maps get layers (LightView::has_maps); at least one has.
    ShadowMaps(const std::vector<LightView>& views, const FrameSamplers& samplers, const SceneDrawing& drawing)
        : views_(views), samplers_(samplers), drawing_(drawing) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override;
    void create_pipelines(const PipelineInputs& in) override;
    const char* name() const override { return "shadow_maps"; }

private:
    const std::vector<LightView>& views_;
    FrameSamplers samplers_;
    const SceneDrawing& drawing_;
    graph::PassHandle first_layer_, combine_;  // every layer's passes share the first one's pipeline
};

}  // namespace xilight::render
