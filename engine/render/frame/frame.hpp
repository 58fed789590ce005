// The frame: the list of its features, declared into one render graph. The
// declaration is a pure function of the settings, the light views, the probes'
// layout and the handles of what the frame imports, so the renderer and the
// GPU-free tests (tests/unit/render/test_frame_plan.cpp) declare the same frame.
#pragma once

#include "render/frame/feature.hpp"
#include "render/frame/probe_gi.hpp"
#include "render/frame/scene_drawing.hpp"
#include "render/light_view.hpp"
#include "render/samplers.hpp"
#include "render/settings.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace xilight::render {

struct FrameInputs {
    const RenderSettings& settings;        // checked (Renderer)
    const std::vector<LightView>& lights;  // one per rendered light
    graph::ImportedBuffer vertices, indices;
    FrameSamplers samplers;
    const SceneDrawing& drawing;                      // what the passes record
    std::optional<graph::ImportedBuffer> hemisphere;  // seed with shadow maps: the N directions
    std::optional<ProbeGiInputs> probes;              // Indirect::probes
    // Where the radiance goes: the caller's passes (FrameOutput::consume), or
    // else a copy into `readback`.
    std::function<void(graph::Graph&, graph::ImageHandle radiance)> consume;
    std::optional<graph::ImportedBuffer> readback;
};

// The frame's features in its order, and which passes each added.
struct FrameFeatures {
    std::vector<std::unique_ptr<FrameFeature>> list;  // their passes' callbacks point into them
    // list[i]'s passes are the graph's passes from first_pass[i] to the next feature's first.
    std::vector<std::uint32_t> first_pass;
    const ProbeGi* probes = nullptr;  // among them, with probes

    // The index in `list` of the feature that added the graph's pass `pass`.
    std::size_t feature_of(std::uint32_t pass) const;
};

struct DeclaredFrame {
    graph::Graph graph;
    FrameFeatures features;
    graph::BufferHandle uniforms;  // FrameUniforms, written by the host for each frame
};

// Whether any light has shadow maps: without, the frame has no shadow passes.
bool has_shadow_maps(const std::vector<LightView>& lights);

DeclaredFrame declare_frame(const FrameInputs& in);

}  // namespace xilight::render
