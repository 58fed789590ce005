#include "render/frame/scene_drawing.hpp"

#include <algorithm>

namespace xilight::render {
namespace {

void bind_geometry(const graph::PassContext& pass, const SceneGeometry& geometry) {
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = pass.buffer(geometry.vertices);
    vkCmdBindVertexBuffers(pass.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(pass.cmd, pass.buffer(geometry.indices), 0, VK_INDEX_TYPE_UINT32);
}

void bind_pass_set(const graph::PassContext& pass, const PassPipeline& p) {
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &set, 0, nullptr);
}

}  // namespace

void begin_shader_made_draw(const graph::PassContext& pass, const PassPipeline& p) {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    vkCmdSetDepthBias(pass.cmd, 0.0f, 0.0f, 0.0f);
    bind_pass_set(pass, p);
}

SceneDrawing::SceneDrawing(const std::vector<Draw>& draws, const MaterialSet* materials)
    : draws_(draws), materials_(materials),
      has_mask_(std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.mask; })) {}

void SceneDrawing::draw_camera(const graph::PassContext& pass, const SceneGeometry& geometry, const PassPipeline& p,
                               bool materials, VkPipeline blend) const {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    bind_pass_set(pass, p);
    bind_geometry(pass, geometry);
    auto draw = [&](const Draw& d) {
        vkCmdSetCullMode(pass.cmd, d.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
        // Emitters often lie in a surface (the Cornell box's light in its
        // ceiling): pull them forward so they win the depth test.
        vkCmdSetDepthBias(pass.cmd, d.emitter ? -4.0f : 0.0f, 0.0f, d.emitter ? -4.0f : 0.0f);
        if (materials) {
            const VkDescriptorSet material = materials_->set(d.material);
            vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 1, 1, &material, 0, nullptr);
        }
        vkCmdDrawIndexed(pass.cmd, d.index_count, 1, d.first_index, 0, 0);
    };
    std::vector<const Draw*> blended;
    for (const Draw& d : draws_) {
        if (d.blend && materials) {
            blended.push_back(&d);
        } else {
            draw(d);
        }
    }
    if (blended.empty()) return;
    std::stable_sort(blended.begin(), blended.end(), [&](const Draw* a, const Draw* b) {
        return glm::distance(a->centroid, eye_) > glm::distance(b->centroid, eye_);
    });
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blend);
    for (const Draw* d : blended) draw(*d);
}

void SceneDrawing::draw_shadow(const graph::PassContext& pass, const SceneGeometry& geometry,
                               const PassPipeline& shadow, const PassPipeline& masked, VkCullModeFlags cull,
                               std::uint32_t layer, std::uint32_t size) const {
    const VkViewport viewport{0, 0, float(size), float(size), 0, 1};
    const VkRect2D scissor{{0, 0}, {size, size}};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    bind_pass_set(pass, shadow);
    vkCmdPushConstants(pass.cmd, shadow.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(layer), &layer);
    bind_geometry(pass, geometry);
    for (const Draw& draw : draws_) {
        if (draw.mask) continue;
        // A double-sided surface has both orientations, so both maps see it.
        vkCmdSetCullMode(pass.cmd, draw.double_sided ? VkCullModeFlags{VK_CULL_MODE_NONE} : cull);
        vkCmdDrawIndexed(pass.cmd, draw.index_count, 1, draw.first_index, 0, 0);
    }
    if (!has_mask_) return;
    // MASK materials last, each with its material's texture to cut holes by.
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, masked.pipeline);
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, masked.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(pass.cmd, masked.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(layer), &layer);
    for (const Draw& draw : draws_) {
        if (!draw.mask) continue;
        vkCmdSetCullMode(pass.cmd, draw.double_sided ? VkCullModeFlags{VK_CULL_MODE_NONE} : cull);
        const VkDescriptorSet material = materials_->set(draw.material);
        vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, masked.layout, 1, 1, &material, 0, nullptr);
        vkCmdDrawIndexed(pass.cmd, draw.index_count, 1, draw.first_index, 0, 0);
    }
}

}  // namespace xilight::render
