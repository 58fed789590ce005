#include "render/frame/ao_view.hpp"

#include "ao_view.glsl"
#include "render/bindings.hpp"
#include "render/frame/forward_shading.hpp"
#include "render/frame/scene_drawing.hpp"

#include <optional>

namespace xilight::render {

void AoView::add_passes(graph::Graph& g, FrameBlackboard& board) {
    const char* self = "the ambient-occlusion view";
    const SceneGeometry& geometry = board.get<SceneGeometry>(self);
    const ShadedImage& shaded = board.get<ShadedImage>(self);
    // The view has the frame's samples, so that a later view draws over it
    // with the camera's depth; every sample of a pixel is the same.
    const auto samples = static_cast<VkSampleCountFlagBits>(msaa_);
    const bool multisampled = samples != VK_SAMPLE_COUNT_1_BIT;
    graph::ImageHandle occlusion = g.create_image({.name = multisampled ? "ao_msaa" : "ao",
                                                   .format = radiance_format,
                                                   .extent = {size_.x, size_.y},
                                                   .samples = samples});
    std::optional<graph::ImageHandle> resolved;
    if (multisampled && resolves_) resolved = create_resolved_radiance(g, size_);
    pass_ = g.add_pass("ao_view", PassKind::graphics,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read, {.binding = binding::frame});
                   b.read(shaded.depth, Usage::sampled_fragment,
                          {.binding = BINDING_AO_DEPTH, .sampler = samplers_.nearest});
                   // The triangle covers every pixel: nothing to load or clear.
                   AttachmentOps colour = AttachmentOps::keep();
                   colour.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
                   if (resolved) colour.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
                   occlusion = b.color_attachment(occlusion, colour);
                   if (resolved) resolved = b.resolve_attachment(*resolved, occlusion);
               },
               [this](const PassContext& pass) {
                   begin_shader_made_draw(pass, pipelines().view);
                   vkCmdDraw(pass.cmd, 3, 1, 0, 0);
               });
    board.put(ShadedImage{resolved.value_or(occlusion), shaded.depth, multisampled && !resolved});
}

void AoView::create_pipelines(const PipelineInputs& in) {
    using shaders::Variant;
    auto made = std::make_unique<AoViewPipelines>(in.context.device());
    PipelineSet& set = made->owned;
    made->view = set.layouts(in.frame, pass_);
    const gpu::ShaderModule vertex = set.module(in.code, Variant::ao_view_vert);
    const gpu::ShaderModule fragment =
        set.module(in.code, msaa_ > 1 ? Variant::ao_view_multisampled_frag : Variant::ao_view_frag);
    made->view.pipeline = set.graphics({.layout = made->view.layout, .vertex = vertex.handle(),
                                        .fragment = fragment.handle(), .colour = true, .specular = false,
                                        .cull = VK_CULL_MODE_NONE, .cull_is_dynamic = false,
                                        .depth_compare = VK_COMPARE_OP_ALWAYS, .scene_vertices = false,
                                        .depth_write = false, .samples = static_cast<VkSampleCountFlagBits>(msaa_),
                                        .depth_attachment = false});
    pipelines_ = std::move(made);
}

}  // namespace xilight::render
