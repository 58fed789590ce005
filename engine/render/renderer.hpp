// Renders a scene with one technique through the render graph. The renderer
// checks the settings, holds what lives longer than a frame (the scene's
// buffers, materials, probes) and compiles the frame its features declare
// (frame/frame.hpp): shadow maps, the probes' indirect light, forward
// shading, the probe view, then a readback or the caller's passes.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "render/frame/frame.hpp"
#include "render/light_view.hpp"
#include "render/material_set.hpp"
#include "render/options.hpp"
#include "render/pipelines.hpp"
#include "render/probe_state.hpp"
#include "render/probe_volume.hpp"
#include "render/samplers.hpp"
#include "render/scene_buffers.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"
#include "xilight/graph/executable.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace xilight::render {

// What the indirect light's probes did in the last frame.
struct GiReport {
    std::uint32_t probes = 0;     // in the grid
    std::uint32_t active = 0;     // switched on (near a surface, not inside geometry)
    std::uint32_t relocated = 0;  // moved off geometry
    std::uint32_t rays = 0;       // per probe
    glm::uvec3 counts{0};         // per axis
    glm::vec3 spacing{0.0f};
    std::uint32_t updates = 0;      // run so far (the still frame's, or the viewer's since the start)
    std::uint32_t max_updates = 0;  // a still frame's limit
    bool converged = false;
    float last_change = 0.0f;  // relative change of the last update
    double capture_ms = 0.0;   // CPU, once
};

// A frame feature's share of the frame's GPU time: its passes' medians summed.
struct FeatureTiming {
    std::string feature;  // FrameFeature::name()
    double milliseconds = 0.0;
};

struct FrameResult {
    glm::uvec2 size{0, 0};
    std::vector<float> rgba;                  // linear radiance, rows top to bottom
    std::vector<graph::PassTiming> pass_ms;   // median GPU time of each pass over the executions
    std::vector<FeatureTiming> feature_ms;    // each feature's, in the frame's order
    double probe_ms = 0.0;                    // the probes' feature's (with probes)
    std::vector<double> frame_ms;             // GPU time of each execution, all passes
    std::optional<GiReport> gi;               // with probes
};

// Where the frame's radiance goes after the forward pass. Without `consume`,
// a readback pass copies it into a host buffer and render() returns it
// (xilight render). With it, the graph ends with the passes `consume` adds,
// which read the radiance image (sampled_fragment or transfer_src); the
// viewer's encode it into an imported swapchain image. It is called each time
// the graph is built, and its passes' callbacks must outlive the Renderer's graph.
struct FrameOutput {
    std::function<void(graph::Graph&, graph::ImageHandle radiance)> consume;
    std::uint32_t frames_in_flight = 1;
};

class Renderer {
public:
    // Checks and completes the settings against the scene and the device
    // (defaults resolved, out-of-range values clamped with a note); a setting
    // it cannot render with throws SettingError (render/options.hpp).
    // `replaced`: the renderer this one takes the place of, of the same scene
    // in other settings or another pose (the viewer's changes and animation).
    // Its pipelines are taken over when the new frame's passes are built
    // alike (pipeline_key), and its probes' irradiance when their grid is the
    // same, the updates starting again from it; what is not taken is made
    // afresh. No execution of its frame may be pending, and it must not
    // record again.
    Renderer(const gpu::Context& context, const scene::Scene& scene, RenderSettings settings, FrameOutput output = {},
             const ShaderCode& shaders = ShaderCode::built_in(), Renderer* replaced = nullptr);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Executes the frame `executions` times (recorded once: a still frame
    // converges its probes within itself). Readback output only.
    FrameResult render(std::uint32_t executions = 1);

    // Records the next frame into `cmd` and fills its uniforms (the camera
    // as set_camera() left it), for a caller that submits it itself.
    void record(VkCommandBuffer cmd);
    // Where the camera is for the frames recorded from now on.
    void set_camera(const std::optional<CameraPose>& camera);
    // A new image size: rebuilds and recompiles the graph (new transients).
    // No execution of the frame may be pending on the GPU.
    void resize(glm::uvec2 size);
    // The debug views to draw (RenderSettings::show): recompiles the graph (and
    // its pipelines), keeping what the probes have converged to. No execution
    // may be pending.
    void set_show(const std::vector<std::string>& show);
    graph::ExecutableGraph& frame_graph() { return *graph_; }
    const graph::ExecutableGraph& frame_graph() const { return *graph_; }
    // The probes' progress as the last finished frame reported it (with probes).
    std::optional<GiReport> gi_report() const;

    const RenderSettings& settings() const { return settings_; }
    const scene::Scene& scene() const { return scene_; }  // as rendered: with the light moved where settings say
    float radius() const { return radius_; }
    glm::vec3 ambient() const { return ambient_; }
    // Each rendered light's shadow-map layout, in the scene's order: one map or
    // a cube of faces (phong renders none). The frame renders at most
    // max_lights lights.
    const std::vector<LightView>& light_views() const { return light_views_; }
    // Whether any light has shadow maps: without, the frame has no shadow passes.
    bool has_shadow_maps() const;
    const std::vector<std::string>& notes() const { return notes_; }  // what was adjusted, one line each

private:
    // The frame's inputs as the renderer holds them (frame/frame.hpp).
    FrameInputs frame_inputs() const;
    // Declares the frame and makes its features' pipelines, or takes them:
    // from this renderer's last frame (`keep_pipelines`: a new size), or
    // from `replaced`'s where they fit (pipeline_key); the rest is made afresh.
    void compile_frame(const ShaderCode& shaders, Renderer* replaced = nullptr, bool keep_pipelines = false);
    // A directional light's cascades follow the camera (render/cascades.hpp).
    void fit_cascades_to_camera();
    void write_uniforms();

    const gpu::Context& context_;
    std::vector<std::string> notes_;  // before settings_: checking the settings adds to it
    RenderSettings settings_;
    // The scene with settings_.light_position and light_radius applied.
    std::optional<scene::Scene> adjusted_scene_;
    const scene::Scene& scene_;  // the caller's scene or adjusted_scene_
    FrameOutput output_;
    float radius_ = 0.0f;
    glm::vec3 ambient_{0.0f};
    std::vector<LightView> light_views_;  // one per rendered light
    SceneBuffers buffers_;
    MaterialSet materials_;
    Samplers samplers_;
    SceneDrawing drawing_;
    std::optional<gpu::Buffer> hemisphere_;
    std::unique_ptr<ProbeVolume> probes_;  // Indirect::probes only
    std::unique_ptr<ProbeState> probe_state_;  // progressive probes: kept across graph rebuilds
    std::optional<gpu::Buffer> readback_;  // readback output only
    std::optional<gpu::Buffer> gi_report_;  // with probes: the status the last frame left
    // Of the compiled frame: its features (with their pipelines), what decided
    // their pipelines, and its uniforms.
    FrameFeatures features_;
    std::string pipeline_key_;
    graph::BufferHandle uniforms_;
    std::unique_ptr<graph::ExecutableGraph> graph_;
};

}  // namespace xilight::render
