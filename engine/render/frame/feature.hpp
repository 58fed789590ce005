// A frame feature: one technique's part of the frame. It declares its passes
// (reading what earlier features put on the blackboard and putting what it
// makes), then makes the pipelines of the passes it declared, or takes them
// from the same feature of a frame whose pipelines fit (pipeline_key). The
// declaration needs no GPU: features are built from settings, light views,
// layouts and handles, so a unit test declares the real frame on a fake
// device. The frame is the list of features (frame.cpp).
#pragma once

#include "gpu/context.hpp"
#include "render/frame/blackboard.hpp"
#include "render/pipelines.hpp"
#include "render/scene_buffers.hpp"
#include "render/settings.hpp"
#include "xilight/graph/executable.hpp"
#include "xilight/graph/graph.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace xilight::render {

// The graph's names that features declare their passes with.
using graph::AttachmentOps;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Usage;

// What a feature's pipelines are made from, once the frame is declared.
struct PipelineInputs {
    const gpu::Context& context;
    const graph::Graph& frame;  // as the features declared it
    const RenderSettings& settings;
    const SceneBuffers& scene;  // what the materials need: specular lobes, blending, masks, textures, vertex colours
    VkDescriptorSetLayout material_layout;  // set 1 of the passes that bind each draw's material
    const ShaderCode& code;
};

class FrameFeature {
public:
    virtual ~FrameFeature() = default;
    // What --stats and -v call its share of the frame's time.
    virtual const char* name() const = 0;
    // Every pass it adds belongs to it (DeclaredFrame::passes_of).
    virtual void add_passes(graph::Graph& g, FrameBlackboard& board) = 0;
    // After add_passes: the pipelines its passes record with (none by default).
    virtual void create_pipelines(const PipelineInputs&) {}
    // Instead of create_pipelines: `same`'s, the same feature of a frame with this frame's pipeline_key.
    virtual void take_pipelines(FrameFeature&) {}
    // After each recording: its host-written buffers (graph::HostAccess::write)
    // in the copy that the frame just recorded reads (none by default).
    virtual void write_host(graph::ExecutableGraph&) const {}
};

// A feature whose passes record with `Pipelines`: a struct of its
// PassPipelines with the PipelineSet that owns them, made by the feature's
// create_pipelines and read by its passes' callbacks.
template <typename Pipelines>
class FeatureWithPipelines : public FrameFeature {
public:
    void take_pipelines(FrameFeature& same) final {
        auto* other = dynamic_cast<FeatureWithPipelines*>(&same);
        if (!other || !other->pipelines_) {
            throw std::logic_error("take_pipelines: the frame's features differ from the frame it takes pipelines from");
        }
        pipelines_ = std::move(other->pipelines_);
    }

protected:
    const Pipelines& pipelines() const { return *pipelines_; }
    std::unique_ptr<Pipelines> pipelines_;
};

}  // namespace xilight::render
