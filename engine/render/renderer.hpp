// Renders a scene with one technique through the render graph: shadow
// passes, combine, forward lighting, readback.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "render/light_view.hpp"
#include "render/pipelines.hpp"
#include "render/scene_buffers.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"
#include "xilight/graph/executable.hpp"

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

class Renderer {
public:
    // Checks and completes the settings against the scene and the device
    // (defaults resolved, out-of-range values clamped with a note).
    Renderer(const gpu::Context& context, const scene::Scene& scene, RenderSettings settings);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Executes the compiled frame `executions` times (recorded once).
    FrameResult render(std::uint32_t executions = 1);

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

    const gpu::Context& context_;
    const scene::Scene& scene_;
    RenderSettings settings_;
    std::vector<std::string> notes_;
    float radius_ = 0.0f;
    glm::vec3 ambient_{0.0f};
    LightView light_view_;
    SceneBuffers buffers_;
    Pipelines pipelines_;
    gpu::Buffer uniforms_;
    std::optional<gpu::Buffer> hemisphere_;
    gpu::Buffer readback_;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet forward_set_ = VK_NULL_HANDLE;
    VkDescriptorSet shadow_set_ = VK_NULL_HANDLE;
    VkDescriptorSet combine_set_ = VK_NULL_HANDLE;
    // Handles the descriptors need once the graph has made the images.
    graph::ImageHandle front_faces_, back_faces_, combined_;
    std::unique_ptr<graph::ExecutableGraph> graph_;
};

}  // namespace xilight::render
