// The thesis's two depth-only shadow maps of each light and their combination (shaders/combine.comp).
#include "render/bindings.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <string>

namespace xilight::render {

using graph::AttachmentOps;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using graph::Usage;

namespace {

// The passes of one layer are called after its light, when the frame has
// several, its eye, when the light has several (soft), and its cube face or
// cascade: shadow_back_faces_culled_light1_eye3_front, ..._cascade0, ..._whole
std::string layer_pass(const char* pass, std::size_t light, std::size_t lights, const LightView& view,
                       std::uint32_t layer) {
    std::string name = pass;
    if (lights > 1) name += "_light" + std::to_string(light);
    if (view.eyes.size() > 1) name += "_eye" + std::to_string(layer / view.faces);
    if (view.cube()) name += std::string("_") + cube_face_names[layer % view.faces];
    if (view.cascaded()) name += layer + 1 < view.layers() ? "_cascade" + std::to_string(layer) : std::string("_whole");
    return name;
}

}  // namespace

graph::ImageHandle Renderer::add_shadow_passes(graph::Graph& g, const FrameResources& f, FramePasses& passes) {
    // One array holds every light's layers (its map or cube faces, light_view.hpp),
    // an array even with one: one shader for all. A light's layers use the first
    // map_size texels of the array's side, the largest light's.
    std::uint32_t layers = 0, side = 1;
    for (const LightView& view : light_views_) {
        layers += view.layers();
        side = std::max(side, view.map_size);
    }
    auto layered = [&](const char* name, VkFormat format) {
        return graph::ImageDesc{.name = name, .format = format, .extent = {side, side}, .array_layers = layers,
                                .type = graph::ImageType::image_2d_array};
    };
    graph::ImageHandle front_faces = g.create_image(layered("shadow_front_faces", depth_format));
    graph::ImageHandle back_faces = g.create_image(layered("shadow_back_faces", depth_format));
    graph::ImageHandle combined = g.create_image(layered("shadow_combined", combined_shadow_format));
    // The light's depth is reversed (light_view.hpp): 0 is the far plane, where nothing is.
    const AttachmentOps clear_far = AttachmentOps::clear_depth(0.0f);
    // One depth-only pass into one layer of `maps`, culling `cull`.
    auto add_depth_pass = [&](const std::string& name, graph::ImageHandle& maps, VkCullModeFlags cull,
                              std::uint32_t layer, std::uint32_t size) {
        const graph::PassHandle pass = g.add_pass(name, PassKind::graphics,
                   [&](PassBuilder& b) {
                       b.read(f.uniforms, Usage::uniform_read, {.binding = binding::frame});
                       b.read(f.vertices, Usage::vertex_input);
                       b.read(f.indices, Usage::vertex_input);
                       maps = b.depth_attachment(maps, clear_far, graph::Subresources::layer(layer));
                   },
                   [this, f, cull, layer, size](const PassContext& pass) { draw_shadow(pass, f, cull, layer, size); });
        if (!passes.shadow) passes.shadow = pass;
    };
    std::uint32_t layer = 0;
    for (std::size_t light = 0; light < light_views_.size(); ++light) {
        const LightView& view = light_views_[light];
        for (std::uint32_t own = 0; own < view.layers(); ++own, ++layer) {
            add_depth_pass(layer_pass("shadow_back_faces_culled", light, light_views_.size(), view, own), front_faces,
                           VK_CULL_MODE_BACK_BIT, layer, view.map_size);
            add_depth_pass(layer_pass("shadow_front_faces_culled", light, light_views_.size(), view, own), back_faces,
                           VK_CULL_MODE_FRONT_BIT, layer, view.map_size);
        }
    }
    passes.combine = g.add_pass("combine", PassKind::compute,
               [&](PassBuilder& b) {
                   b.read(f.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                   b.read(front_faces, Usage::sampled_compute,
                          {.binding = binding::combine_front_faces, .sampler = samplers_.nearest});
                   b.read(back_faces, Usage::sampled_compute,
                          {.binding = binding::combine_back_faces, .sampler = samplers_.nearest});
                   combined = b.write(combined, Usage::storage_write_compute, {.binding = binding::combine_output});
               },
               [this, layers, side](const PassContext& pass) {
                   const PassPipeline& p = pipelines_->combine;
                   vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
                   const VkDescriptorSet set = pass.descriptor_set();
                   vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
                   const std::uint32_t groups = (side + 7) / 8;
                   vkCmdDispatch(pass.cmd, groups, groups, layers);
               });
    return combined;
}

void Renderer::draw_shadow(const PassContext& pass, const FrameResources& f, VkCullModeFlags cull,
                           std::uint32_t layer, std::uint32_t size) const {
    const VkViewport viewport{0, 0, float(size), float(size), 0, 1};
    const VkRect2D scissor{{0, 0}, {size, size}};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    const PassPipeline& p = pipelines_->shadow;
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(pass.cmd, p.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(layer), &layer);
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = pass.buffer(f.vertices);
    vkCmdBindVertexBuffers(pass.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(pass.cmd, pass.buffer(f.indices), 0, VK_INDEX_TYPE_UINT32);
    for (const Draw& draw : buffers_.draws) {
        if (draw.mask) continue;
        // A double-sided surface has both orientations, so both maps see it.
        vkCmdSetCullMode(pass.cmd, draw.double_sided ? VkCullModeFlags{VK_CULL_MODE_NONE} : cull);
        vkCmdDrawIndexed(pass.cmd, draw.index_count, 1, draw.first_index, 0, 0);
    }
    if (!buffers_.has_mask) return;
    // MASK materials last, each with its material's texture to cut holes by.
    const PassPipeline& masked = pipelines_->shadow_masked;
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, masked.pipeline);
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, masked.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(pass.cmd, masked.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(layer), &layer);
    for (const Draw& draw : buffers_.draws) {
        if (!draw.mask) continue;
        vkCmdSetCullMode(pass.cmd, draw.double_sided ? VkCullModeFlags{VK_CULL_MODE_NONE} : cull);
        const VkDescriptorSet material = materials_.set(draw.material);
        vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, masked.layout, 1, 1, &material, 0, nullptr);
        vkCmdDrawIndexed(pass.cmd, draw.index_count, 1, draw.first_index, 0, 0);
    }
}

}  // namespace xilight::render
