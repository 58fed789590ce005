#include "render/frame/probe_view.hpp"

#include "render/bindings.hpp"
#include "render/frame/forward_shading.hpp"
#include "render/frame/scene_drawing.hpp"
#include "render/frame/probe_gi.hpp"

namespace xilight::render {

void ProbeView::add_passes(graph::Graph& g, FrameBlackboard& board) {
    const char* self = "the probe view";
    const SceneGeometry& geometry = board.get<SceneGeometry>(self);
    const ProbeIrradiance& probes = board.get<ProbeIrradiance>(self);
    const ShadedImage& shaded = board.get<ShadedImage>(self);
    graph::ImageHandle radiance = shaded.radiance;  // multisampled, when the frame is and no pass resolved it
    std::optional<graph::ImageHandle> resolved;
    if (shaded.multisampled && resolves_) resolved = create_resolved_radiance(g, size_);
    const std::uint32_t count = probes.count;
    pass_ = g.add_pass("probe_view", graph::PassKind::graphics,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read, {.binding = binding::frame});
                   b.read(probes.uniforms, Usage::uniform_read, {.binding = binding::probe_uniforms});
                   b.read(probes.probes, Usage::storage_read_vertex, {.binding = binding::probe_data});
                   b.read(probes.irradiance, Usage::sampled_fragment,
                          {.binding = binding::probe_irradiance, .sampler = samplers_.linear});
                   AttachmentOps colour = AttachmentOps::keep();
                   if (resolved) colour.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
                   radiance = b.color_attachment(radiance, colour);
                   b.depth_read(shaded.depth);
                   if (resolved) resolved = b.resolve_attachment(*resolved, radiance);
               },
               [this, count](const PassContext& pass) {
                   begin_shader_made_draw(pass, pipelines().view);
                   vkCmdDraw(pass.cmd, 6, count, 0, 0);
               });
    board.put(ShadedImage{resolved.value_or(radiance), shaded.depth, shaded.multisampled && !resolved});
}

void ProbeView::create_pipelines(const PipelineInputs& in) {
    using shaders::Variant;
    auto made = std::make_unique<ProbeViewPipelines>(in.context.device());
    PipelineSet& set = made->owned;
    made->view = set.layouts(in.frame, pass_);
    const gpu::ShaderModule vertex = set.module(in.code, Variant::probe_view_vert);
    const gpu::ShaderModule fragment = set.module(in.code, Variant::probe_view_frag);
    made->view.pipeline = set.graphics({.layout = made->view.layout, .vertex = vertex.handle(),
                                        .fragment = fragment.handle(), .colour = true, .specular = false,
                                        .cull = VK_CULL_MODE_NONE, .cull_is_dynamic = false,
                                        .depth_compare = VK_COMPARE_OP_LESS, .scene_vertices = false,
                                        .depth_write = false,
                                        .samples = static_cast<VkSampleCountFlagBits>(in.settings.msaa)});
    pipelines_ = std::move(made);
}

}  // namespace xilight::render
