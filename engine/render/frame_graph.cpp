// The frame as a render graph: what each pass reads and writes, and what it
// records. The graph decides order, memory and barriers.
#include "render/renderer.hpp"

namespace xilight::render {

using graph::AttachmentOps;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Usage;

graph::Graph Renderer::build_frame_graph() {
    graph::Graph g;
    const VkExtent2D extent{settings_.size.x, settings_.size.y};
    graph::ImageHandle radiance = g.create_image({"radiance", radiance_format, extent});
    graph::ImageHandle depth = g.create_image({"camera_depth", depth_format, extent});
    std::optional<graph::BufferHandle> readback;
    if (!output_.consume) {
        readback = g.import_buffer({.desc = {"readback", readback_->size()},
                                    .buffer = readback_->handle(),
                                    .final = graph::state_after(Usage::host_read)});
    }
    std::optional<graph::ImageHandle> shadow;
    if (settings_.technique != Technique::phong) shadow = add_shadow_passes(g);
    add_forward_pass(g, shadow, radiance, depth);
    if (readback) {
        add_readback_pass(g, radiance, *readback);
    } else {
        output_.consume(g, radiance);
    }
    return g;
}

// The thesis's two depth-only maps and their combination (shaders/combine.comp).
graph::ImageHandle Renderer::add_shadow_passes(graph::Graph& g) {
    const VkExtent2D map{settings_.shadow_map, settings_.shadow_map};
    front_faces_ = g.create_image({"shadow_front_faces", depth_format, map});
    back_faces_ = g.create_image({"shadow_back_faces", depth_format, map});
    combined_ = g.create_image({"shadow_combined", combined_shadow_format, map});
    // The light's depth is reversed (light_view.hpp): 0 is the far plane, where nothing is.
    const AttachmentOps clear_far = AttachmentOps::clear_depth(0.0f);
    g.add_pass("shadow_back_faces_culled", PassKind::graphics,
               [&](PassBuilder& b) { front_faces_ = b.depth_attachment(front_faces_, clear_far); },
               [this](const PassContext& pass) { draw_shadow(pass, VK_CULL_MODE_BACK_BIT); });
    g.add_pass("shadow_front_faces_culled", PassKind::graphics,
               [&](PassBuilder& b) { back_faces_ = b.depth_attachment(back_faces_, clear_far); },
               [this](const PassContext& pass) { draw_shadow(pass, VK_CULL_MODE_FRONT_BIT); });
    g.add_pass("combine", PassKind::compute,
               [&](PassBuilder& b) {
                   b.read(front_faces_, Usage::sampled_compute);
                   b.read(back_faces_, Usage::sampled_compute);
                   combined_ = b.write(combined_, Usage::storage_write_compute);
               },
               [this](const PassContext& pass) {
                   vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_.combine.pipeline);
                   vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_.combine.layout, 0, 1,
                                           &combine_set_, 0, nullptr);
                   const std::uint32_t groups = (settings_.shadow_map + 7) / 8;
                   vkCmdDispatch(pass.cmd, groups, groups, 1);
               });
    return combined_;
}

void Renderer::add_forward_pass(graph::Graph& g, std::optional<graph::ImageHandle> shadow,
                                graph::ImageHandle& radiance, graph::ImageHandle& depth) {
    g.add_pass("forward", PassKind::graphics,
               [&](PassBuilder& b) {
                   if (shadow) b.read(*shadow, Usage::sampled_fragment);
                   radiance = b.color_attachment(radiance, AttachmentOps::clear_color(0, 0, 0, 1));
                   depth = b.depth_attachment(depth, AttachmentOps::clear_depth(1.0f));
               },
               [this](const PassContext& pass) { draw_forward(pass); });
}

void Renderer::add_readback_pass(graph::Graph& g, graph::ImageHandle radiance, graph::BufferHandle& readback) {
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
