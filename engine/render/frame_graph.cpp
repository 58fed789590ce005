// The frame as a render graph: what each pass reads and writes, and what it
// records. The graph decides order, memory, barriers and descriptor sets.
#include "render/bindings.hpp"
#include "render/camera_pose.hpp"
#include "render/frame_uniforms.hpp"
#include "render/renderer.hpp"

#include <algorithm>

namespace xilight::render {

using graph::AttachmentOps;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Usage;

graph::Graph Renderer::build_frame_graph(FramePasses& passes) {
    graph::Graph g;
    const FrameResources f = frame_resources(g);
    std::optional<graph::ImageHandle> shadow, probe_irradiance;
    std::optional<IndirectLight> indirect;
    // No light with maps (phong, or nothing to shadow): no shadow passes.
    if (has_shadow_maps()) shadow = add_shadow_passes(g, f, passes);
    if (probes_) {
        probe_irradiance = add_gi_passes(g, f, shadow, passes);
        indirect = add_gather_passes(g, f, *probe_irradiance, passes);
    }
    // With multisampling, the last pass that draws into the multisampled
    // radiance resolves it: the probe view when it draws, else the forward pass.
    const bool probe_view = settings_.show_probes && probe_irradiance;
    const Shaded shaded = add_forward_pass(g, f, shadow, indirect, !probe_view, passes);
    graph::ImageHandle radiance = shaded.radiance;
    if (probe_view) radiance = add_probe_view_pass(g, f, *probe_irradiance, shaded, passes);
    if (output_.consume) {
        output_.consume(g, radiance);
    } else {
        add_readback_pass(g, f, radiance);
    }
    return g;
}

Renderer::FrameResources Renderer::frame_resources(graph::Graph& g) {
    FrameResources f;
    // Written by the host for each frame (frames in flight have a copy each).
    f.uniforms = uniforms_ = g.create_buffer({"frame_uniforms", sizeof(FrameUniforms), graph::HostAccess::write});
    f.vertices = g.import_buffer({.desc = {"vertices", buffers_.vertices.size()}, .buffer = buffers_.vertices.handle()});
    f.indices = g.import_buffer({.desc = {"indices", buffers_.indices.size()}, .buffer = buffers_.indices.handle()});
    if (hemisphere_) {
        f.hemisphere = g.import_buffer({.desc = {"hemisphere", hemisphere_->size()}, .buffer = hemisphere_->handle()});
    }
    if (readback_) {
        f.readback = g.import_buffer({.desc = {"readback", readback_->size()},
                                      .buffer = readback_->handle(),
                                      .final = graph::state_after(Usage::host_read)});
    }
    if (probes_) {
        f.gi_report = g.import_buffer({.desc = {"gi_report", gi_report_->size()},
                                       .buffer = gi_report_->handle(),
                                       .final = graph::state_after(Usage::host_read)});
        f.probe_data = probes_->import_probes(g);
        f.probe_hits = probes_->import_hits(g);
        f.probe_blend_terms = probes_->import_blend_terms(g);
        f.probe_hit_weights = probes_->import_hit_weights(g);
        f.bvh_nodes = probes_->import_bvh_nodes(g);
        f.bvh_triangles = probes_->import_bvh_triangles(g);
        f.bvh_trees = probes_->import_bvh_trees(g);
    }
    return f;
}

Renderer::Shaded Renderer::add_forward_pass(graph::Graph& g, const FrameResources& f,
                                            std::optional<graph::ImageHandle> shadow,
                                            const std::optional<IndirectLight>& indirect, bool last,
                                            FramePasses& passes) {
    const VkExtent2D extent{settings_.size.x, settings_.size.y};
    const auto samples = static_cast<VkSampleCountFlagBits>(settings_.msaa);
    const bool multisampled = samples != VK_SAMPLE_COUNT_1_BIT;
    // Single-sampled, the pass draws the radiance itself; multisampled, it
    // draws "radiance_msaa", which the resolve averages into "radiance".
    graph::ImageHandle radiance = g.create_image(
        {.name = multisampled ? "radiance_msaa" : "radiance", .format = radiance_format, .extent = extent, .samples = samples});
    graph::ImageHandle depth =
        g.create_image({.name = "camera_depth", .format = depth_format, .extent = extent, .samples = samples});
    std::optional<graph::ImageHandle> resolved;
    if (multisampled && last) resolved = resolve_target(g);
    passes.forward = g.add_pass("forward", PassKind::graphics,
               [&](PassBuilder& b) {
                   b.read(f.uniforms, Usage::uniform_read, {.binding = binding::frame});
                   b.read(f.vertices, Usage::vertex_input);
                   b.read(f.indices, Usage::vertex_input);
                   if (shadow) {
                       b.read(*shadow, Usage::sampled_fragment, {.binding = binding::shadow, .sampler = samplers_.nearest});
                   }
                   if (f.hemisphere) b.read(*f.hemisphere, Usage::storage_read_fragment, {.binding = binding::hemisphere});
                   if (indirect) {
                       b.read(indirect->gathered, Usage::sampled_fragment,
                              {.binding = binding::gathered_irradiance, .sampler = samplers_.nearest});
                       b.read(indirect->plane, Usage::sampled_fragment,
                              {.binding = binding::gathered_plane, .sampler = samplers_.nearest});
                   }
                   // Camera rays that leave the scene see the sky, as the probes' rays do.
                   const glm::vec3 sky = settings_.sky;
                   AttachmentOps colour = AttachmentOps::clear_color(sky.r, sky.g, sky.b, 1);
                   AttachmentOps depth_ops = AttachmentOps::clear_depth(1.0f);
                   if (resolved) {  // nothing reads the samples after the resolve
                       colour.store = depth_ops.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
                   }
                   radiance = b.color_attachment(radiance, colour);
                   depth = b.depth_attachment(depth, depth_ops);
                   if (resolved) resolved = b.resolve_attachment(*resolved, radiance);
               },
               [this, f](const PassContext& pass) { draw_geometry(pass, f, pipelines_->forward, true); });
    return {resolved.value_or(radiance), depth};
}

graph::ImageHandle Renderer::resolve_target(graph::Graph& g) const {
    return g.create_image({"radiance", radiance_format, {settings_.size.x, settings_.size.y}});
}

graph::ImageHandle Renderer::add_probe_view_pass(graph::Graph& g, const FrameResources& f,
                                                 graph::ImageHandle probe_irradiance, const Shaded& shaded,
                                                 FramePasses& passes) {
    graph::ImageHandle radiance = shaded.radiance;  // multisampled, when the frame is: this pass resolves it
    std::optional<graph::ImageHandle> resolved;
    if (settings_.msaa > 1) resolved = resolve_target(g);
    const std::uint32_t probes = probes_->grid().probe_count();
    passes.probe_view = g.add_pass("probe_view", PassKind::graphics,
               [&](PassBuilder& b) {
                   b.read(f.uniforms, Usage::uniform_read, {.binding = binding::frame});
                   b.read(*f.probe_data, Usage::storage_read_vertex, {.binding = binding::probe_data});
                   b.read(probe_irradiance, Usage::sampled_fragment,
                          {.binding = binding::probe_irradiance, .sampler = samplers_.linear});
                   AttachmentOps colour = AttachmentOps::keep();
                   if (resolved) colour.store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
                   radiance = b.color_attachment(radiance, colour);
                   b.depth_read(shaded.depth);
                   if (resolved) resolved = b.resolve_attachment(*resolved, radiance);
               },
               [this, probes](const PassContext& pass) {
                   const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
                   const VkRect2D scissor{{0, 0}, pass.render_extent};
                   vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
                   vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
                   vkCmdSetDepthBias(pass.cmd, 0.0f, 0.0f, 0.0f);
                   const PassPipeline& p = pipelines_->probe_view;
                   vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
                   const VkDescriptorSet set = pass.descriptor_set();
                   vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &set, 0, nullptr);
                   vkCmdDraw(pass.cmd, 6, probes, 0, 0);
               });
    return resolved.value_or(radiance);
}

// The scene as the camera sees it, with `pipeline` (forward.vert's inputs).
// The forward pass binds each draw's material as set 1 and draws blended
// materials last, farthest first; the gi_surface pass needs only the geometry.
void Renderer::draw_geometry(const PassContext& pass, const FrameResources& f, const PassPipeline& p,
                             bool materials) const {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &set, 0, nullptr);
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = pass.buffer(f.vertices);
    vkCmdBindVertexBuffers(pass.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(pass.cmd, pass.buffer(f.indices), 0, VK_INDEX_TYPE_UINT32);
    auto draw = [&](const Draw& d) {
        vkCmdSetCullMode(pass.cmd, d.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
        // Emitters often lie in a surface (the Cornell box's light in its
        // ceiling): pull them forward so they win the depth test.
        vkCmdSetDepthBias(pass.cmd, d.emitter ? -4.0f : 0.0f, 0.0f, d.emitter ? -4.0f : 0.0f);
        if (materials) {
            const VkDescriptorSet material = materials_.set(d.material);
            vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 1, 1, &material, 0, nullptr);
        }
        vkCmdDrawIndexed(pass.cmd, d.index_count, 1, d.first_index, 0, 0);
    };
    std::vector<const Draw*> blended;
    for (const Draw& d : buffers_.draws) {
        if (d.blend && materials) {
            blended.push_back(&d);
        } else {
            draw(d);
        }
    }
    if (blended.empty()) return;
    const glm::vec3 eye = camera_for(scene_, settings_.camera).position;
    std::stable_sort(blended.begin(), blended.end(), [&](const Draw* a, const Draw* b) {
        return glm::distance(a->centroid, eye) > glm::distance(b->centroid, eye);
    });
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_->forward_blend);
    for (const Draw* d : blended) draw(*d);
}

void Renderer::add_readback_pass(graph::Graph& g, const FrameResources& f, graph::ImageHandle radiance) {
    graph::BufferHandle readback = *f.readback;
    g.add_pass("readback", PassKind::transfer,
               [&](PassBuilder& b) {
                   b.read(radiance, Usage::transfer_src);
                   readback = b.write(readback, Usage::transfer_dst);
               },
               [this, radiance, readback](const PassContext& pass) {
                   const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                                  .imageExtent = {settings_.size.x, settings_.size.y, 1}};
                   vkCmdCopyImageToBuffer(pass.cmd, pass.image(radiance), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                          pass.buffer(readback), 1, &region);
               });
}

}  // namespace xilight::render
