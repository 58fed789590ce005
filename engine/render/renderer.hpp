// Renders a scene with one technique through the render graph: shadow
// passes, combine, forward lighting, then a readback or the caller's passes.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "render/light_view.hpp"
#include "render/pipelines.hpp"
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

struct FrameResult {
    glm::uvec2 size{0, 0};
    std::vector<float> rgba;                  // linear radiance, rows top to bottom
    std::vector<graph::PassTiming> pass_ms;   // median GPU time of each pass over the executions
    std::vector<double> frame_ms;             // GPU time of each execution, all passes
};

// Where the frame's radiance goes after the forward pass. Without `consume`,
// a readback pass copies it into a host buffer and render() returns it
// (xilight render). With it, the graph ends with the passes `consume` adds,
// which read the radiance image (sampled_fragment or transfer_src); the
// viewer's encode it into an imported swapchain image. It is called each time
// the graph is built, and its passes' callbacks must outlive the Renderer's graph.
struct FrameOutput {
    std::function<void(graph::Graph&, graph::ImageHandle radiance)> consume;
};

class Renderer {
public:
    // Checks and completes the settings against the scene and the device
    // (defaults resolved, out-of-range values clamped with a note).
    Renderer(const gpu::Context& context, const scene::Scene& scene, RenderSettings settings, FrameOutput output = {},
             const ShaderCode& shaders = ShaderCode::built_in());
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Executes the compiled frame `executions` times (recorded once). Readback output only.
    FrameResult render(std::uint32_t executions = 1);

    // Moves the camera by rewriting the frame's uniforms. No execution of the
    // frame may be pending on the GPU.
    void set_camera(const std::optional<CameraPose>& camera);
    // A new image size: rebuilds and recompiles the graph (new transients).
    // No execution of the frame may be pending on the GPU.
    void resize(glm::uvec2 size);
    // The recorded frame, for a caller that records and submits it itself
    // (rebinding imported images, reading timings).
    graph::ExecutableGraph& frame_graph() { return *graph_; }

    const RenderSettings& settings() const { return settings_; }
    float radius() const { return radius_; }
    glm::vec3 ambient() const { return ambient_; }
    const std::vector<std::string>& notes() const { return notes_; }  // what was adjusted, one line each
    const graph::ExecutableGraph& frame_graph() const { return *graph_; }

private:
    graph::Graph build_frame_graph();
    graph::ImageHandle add_shadow_passes(graph::Graph& g);
    void add_forward_pass(graph::Graph& g, std::optional<graph::ImageHandle> shadow, graph::ImageHandle& radiance,
                          graph::ImageHandle& depth);
    void add_readback_pass(graph::Graph& g, graph::ImageHandle radiance, graph::BufferHandle& readback);
    void draw_shadow(const graph::PassContext& pass, VkCullModeFlags cull) const;
    void draw_forward(const graph::PassContext& pass) const;
    void create_descriptors();
    void compile_frame();
    void upload_uniforms();

    const gpu::Context& context_;
    std::vector<std::string> notes_;  // before settings_: checking the settings adds to it
    RenderSettings settings_;
    std::optional<scene::Scene> moved_light_scene_;  // the scene with settings_.light_position applied
    const scene::Scene& scene_;                     // the caller's scene or moved_light_scene_
    FrameOutput output_;
    float radius_ = 0.0f;
    glm::vec3 ambient_{0.0f};
    LightView light_view_;
    SceneBuffers buffers_;
    Pipelines pipelines_;
    gpu::Buffer uniforms_;
    std::optional<gpu::Buffer> hemisphere_;
    std::optional<gpu::Buffer> readback_;  // readback output only
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet forward_set_ = VK_NULL_HANDLE;
    VkDescriptorSet shadow_set_ = VK_NULL_HANDLE;
    VkDescriptorSet combine_set_ = VK_NULL_HANDLE;
    // Handles the descriptors need once the graph has made the images.
    graph::ImageHandle front_faces_, back_faces_, combined_;
    std::unique_ptr<graph::ExecutableGraph> graph_;
};

}  // namespace xilight::render
