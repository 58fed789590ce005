#include "render/frame/forward_shading.hpp"

#include "render/bindings.hpp"
#include "render/frame/probe_gi.hpp"
#include "render/frame/shadow_maps.hpp"

#include <stdexcept>
#include <string>

namespace xilight::render {

using shaders::Variant;

namespace {

// forward.frag's variant for a technique, with or without the probes' indirect light.
Variant forward_variant(Technique technique, bool probes) {
    switch (technique) {
        case Technique::phong: return probes ? Variant::forward_frag_phong_probes : Variant::forward_frag_phong;
        case Technique::hard: return probes ? Variant::forward_frag_hard_probes : Variant::forward_frag_hard;
        case Technique::seed: return probes ? Variant::forward_frag_seed_probes : Variant::forward_frag_seed;
        case Technique::soft: return probes ? Variant::forward_frag_soft_probes : Variant::forward_frag_soft;
        case Technique::pcf: return probes ? Variant::forward_frag_pcf_probes : Variant::forward_frag_pcf;
        case Technique::pcss: return probes ? Variant::forward_frag_pcss_probes : Variant::forward_frag_pcss;
    }
    throw std::logic_error("forward_variant: a technique without a forward shader");
}

}  // namespace

graph::ImageHandle frame_radiance(const FrameBlackboard& board, const char* reader) {
    const ShadedImage& shaded = board.get<ShadedImage>(reader);
    if (shaded.multisampled) throw std::logic_error(std::string(reader) + " reads a shaded image that no pass resolved");
    return shaded.radiance;
}

graph::ImageHandle create_resolved_radiance(graph::Graph& g, glm::uvec2 size) {
    return g.create_image({"radiance", radiance_format, {size.x, size.y}});
}

void ForwardShading::add_passes(graph::Graph& g, FrameBlackboard& board) {
    const SceneGeometry& geometry = board.get<SceneGeometry>("the forward pass");
    const ShadowTexture* shadow = board.find<ShadowTexture>();
    const GatheredIndirect* indirect = board.find<GatheredIndirect>();
    shadowed_ = shadow != nullptr;
    probes_ = indirect != nullptr;
    std::optional<graph::BufferHandle> hemisphere;
    if (hemisphere_) hemisphere = g.import_buffer(*hemisphere_);
    const VkExtent2D extent{size_.x, size_.y};
    const auto samples = static_cast<VkSampleCountFlagBits>(msaa_);
    const bool multisampled = samples != VK_SAMPLE_COUNT_1_BIT;
    // Single-sampled, the pass draws the radiance itself; multisampled, it
    // draws "radiance_msaa", which the resolve averages into "radiance".
    graph::ImageHandle radiance = g.create_image(
        {.name = multisampled ? "radiance_msaa" : "radiance", .format = radiance_format, .extent = extent, .samples = samples});
    graph::ImageHandle depth =
        g.create_image({.name = "camera_depth", .format = depth_format, .extent = extent, .samples = samples});
    std::optional<graph::ImageHandle> resolved;
    if (multisampled && resolves_) resolved = create_resolved_radiance(g, size_);
    pass_ = g.add_pass("forward", PassKind::graphics,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read, {.binding = binding::frame});
                   b.read(geometry.vertices, Usage::vertex_input);
                   b.read(geometry.indices, Usage::vertex_input);
                   if (shadow) {
                       b.read(shadow->combined, Usage::sampled_fragment,
                              {.binding = binding::shadow, .sampler = samplers_.nearest});
                   }
                   if (hemisphere) b.read(*hemisphere, Usage::storage_read_fragment, {.binding = binding::hemisphere});
                   if (indirect) {
                       b.read(indirect->uniforms, Usage::uniform_read, {.binding = binding::probe_uniforms});
                       b.read(indirect->gathered, Usage::sampled_fragment,
                              {.binding = binding::gathered_irradiance, .sampler = samplers_.nearest});
                       b.read(indirect->plane, Usage::sampled_fragment,
                              {.binding = binding::gathered_plane, .sampler = samplers_.nearest});
                   }
                   // Camera rays that leave the scene see the sky, as the probes' rays do.
                   AttachmentOps colour = AttachmentOps::clear_color(sky_.r, sky_.g, sky_.b, 1);
                   AttachmentOps depth_ops = AttachmentOps::clear_depth(1.0f);
                   if (resolved) {  // nothing reads the samples after the resolve
                       colour.store = depth_ops.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
                   }
                   radiance = b.color_attachment(radiance, colour);
                   depth = b.depth_attachment(depth, depth_ops);
                   if (resolved) resolved = b.resolve_attachment(*resolved, radiance);
               },
               [this, geometry](const PassContext& pass) {
                   const ForwardPipelines& p = pipelines();
                   drawing_.draw_camera(pass, geometry, p.forward, true, p.blend);
               });
    board.put(ShadedImage{resolved.value_or(radiance), depth, multisampled && !resolved});
}

void ForwardShading::create_pipelines(const PipelineInputs& in) {
    auto made = std::make_unique<ForwardPipelines>(in.context.device());
    PipelineSet& set = made->owned;
    made->forward = set.layouts(in.frame, pass_, {in.material_layout});
    // Without shadow passes (no light with something to shadow) every
    // technique lights every point as phong does: its shader declares no maps.
    const Technique technique = shadowed_ ? in.settings.technique : Technique::phong;
    const gpu::ShaderModule vertex = set.module(in.code, Variant::forward_vert);
    const gpu::ShaderModule fragment = set.module(in.code, forward_variant(technique, probes_));
    const GraphicsDesc desc{.layout = made->forward.layout, .vertex = vertex.handle(), .fragment = fragment.handle(),
                            .colour = true, .specular = in.scene.has_specular, .cull = VK_CULL_MODE_NONE,
                            .cull_is_dynamic = true, .depth_compare = VK_COMPARE_OP_LESS,
                            .samples = static_cast<VkSampleCountFlagBits>(in.settings.msaa),
                            .textures = in.scene.has_textures, .vertex_colors = in.scene.has_vertex_colors};
    made->forward.pipeline = set.graphics(desc);
    if (in.scene.has_blend) {
        GraphicsDesc blended = desc;
        blended.depth_write = false;
        blended.blend = true;
        made->blend = set.graphics(blended);
    }
    pipelines_ = std::move(made);
}

}  // namespace xilight::render
