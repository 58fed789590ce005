// Indirect light computed from the scene by a grid of irradiance probes
// (docs/method.md): the probes' updates (probe_updates.cpp) relight and blend
// their captured rays into an irradiance atlas, and the gather
// (probe_gather.cpp) evaluates the probes where the camera looks, at reduced
// resolution, for the forward pass to interpolate.
#pragma once

#include "render/frame/feature.hpp"
#include "render/frame/probe_uniforms.hpp"
#include "render/frame/scene_drawing.hpp"
#include "render/probe_volume.hpp"
#include "render/samplers.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace xilight::render {

// What the frame's probe passes are declared from: the grid's layout and the
// imports of what lives longer than a frame (ProbeVolume, ProbeState), plain
// data that a GPU-free test can make up.
struct ProbeGiInputs {
    std::uint32_t probes = 0;       // in the grid
    std::uint32_t rays = 0;         // per probe
    std::uint32_t max_updates = 0;  // a still frame's updates
    VkExtent2D atlas{};             // the irradiance atlas (gi::AtlasLayout)
    ProbeBuffers buffers;
    ProbeUniforms uniforms{};       // the probes' uniform block, as the host writes it each frame
    graph::ImportedBuffer report;   // host-visible: the status the last frame left (GiStatus)
    // Progressive (the viewer): the irradiance and update status kept from
    // frame to frame; a still frame makes its own and clears them.
    std::optional<graph::ImportedImage> irradiance;
    std::optional<graph::ImportedBuffer> status;
};

// What the probes put on the blackboard.
struct ProbeIrradiance {
    static constexpr const char* blackboard_name = "probes' irradiance";
    graph::ImageHandle irradiance;  // the atlas, converged (a still frame) or one update further (progressive)
    graph::BufferHandle probes;     // their positions and states
    graph::BufferHandle uniforms;   // ProbeUniforms, for every pass that reads the probes
    std::uint32_t count = 0;
};
struct GatheredIndirect {
    static constexpr const char* blackboard_name = "gathered indirect light";
    graph::ImageHandle gathered, plane;  // the irradiance and each sample's plane, at reduced resolution
    graph::BufferHandle uniforms;        // ProbeUniforms, which the upsampling reads
};

struct ProbeGiPipelines {
    explicit ProbeGiPipelines(VkDevice device) : owned(device) {}
    PipelineSet owned;
    PassPipeline direct, check, relight, blend, extrapolate, surface, gather;
};

class ProbeGi final : public FeatureWithPipelines<ProbeGiPipelines> {
public:
    // `size`: the frame's image size, which the gather's resolution follows.
    ProbeGi(ProbeGiInputs inputs, glm::uvec2 size, const FrameSamplers& samplers, const SceneDrawing& drawing)
        : in_(std::move(inputs)), size_(size), samplers_(samplers), drawing_(drawing) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override;
    void create_pipelines(const PipelineInputs& in) override;
    void write_host(graph::ExecutableGraph& frame) const override;
    const char* name() const override { return "probe_gi"; }

private:
    graph::ImageHandle add_updates(graph::Graph& g, const SceneGeometry& geometry, std::optional<graph::ImageHandle> shadow,
                                   graph::BufferHandle probes);
    GatheredIndirect add_gather(graph::Graph& g, const SceneGeometry& geometry, graph::ImageHandle irradiance,
                                graph::BufferHandle probes);
    bool progressive() const { return in_.irradiance.has_value(); }

    ProbeGiInputs in_;
    glm::uvec2 size_;
    FrameSamplers samplers_;
    const SceneDrawing& drawing_;
    graph::BufferHandle uniforms_;  // ProbeUniforms
    bool shadowed_ = false;  // the probes' direct light reads the shadow maps
    // The passes pipelines are made for; every update shares the first one's.
    graph::PassHandle direct_, check_, relight_, blend_, surface_, gather_;
    std::optional<graph::PassHandle> extrapolate_;  // a still frame
};

}  // namespace xilight::render
