#include "render/frame/shadow_maps.hpp"

#include "render/bindings.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace xilight::render {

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

void ShadowMaps::add_passes(graph::Graph& g, FrameBlackboard& board) {
    const SceneGeometry& geometry = board.get<SceneGeometry>("the shadow maps");
    // An array even with one layer: one shader for all. A light's layers use
    // the first map_size texels of the array's side, the largest light's.
    std::uint32_t layers = 0, side = 1;
    for (const LightView& view : views_) {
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
    std::optional<graph::PassHandle> first;
    auto add_depth_pass = [&](const std::string& name, graph::ImageHandle& maps, VkCullModeFlags cull,
                              std::uint32_t layer, std::uint32_t size) {
        const graph::PassHandle pass = g.add_pass(name, PassKind::graphics,
                   [&](PassBuilder& b) {
                       b.read(geometry.uniforms, Usage::uniform_read, {.binding = binding::frame});
                       b.read(geometry.vertices, Usage::vertex_input);
                       b.read(geometry.indices, Usage::vertex_input);
                       maps = b.depth_attachment(maps, clear_far, graph::Subresources::layer(layer));
                   },
                   [this, geometry, cull, layer, size](const PassContext& pass) {
                       const ShadowMapPipelines& p = pipelines();
                       drawing_.draw_shadow(pass, geometry, p.shadow, p.shadow_masked, cull, layer, size);
                   });
        if (!first) first = pass;
    };
    std::uint32_t layer = 0;
    for (std::size_t light = 0; light < views_.size(); ++light) {
        const LightView& view = views_[light];
        for (std::uint32_t own = 0; own < view.layers(); ++own, ++layer) {
            add_depth_pass(layer_pass("shadow_back_faces_culled", light, views_.size(), view, own), front_faces,
                           VK_CULL_MODE_BACK_BIT, layer, view.map_size);
            add_depth_pass(layer_pass("shadow_front_faces_culled", light, views_.size(), view, own), back_faces,
                           VK_CULL_MODE_FRONT_BIT, layer, view.map_size);
        }
    }
    first_layer_ = first.value();
    combine_ = g.add_pass("combine", PassKind::compute,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                   b.read(front_faces, Usage::sampled_compute,
                          {.binding = binding::combine_front_faces, .sampler = samplers_.nearest});
                   b.read(back_faces, Usage::sampled_compute,
                          {.binding = binding::combine_back_faces, .sampler = samplers_.nearest});
                   combined = b.write(combined, Usage::storage_write_compute, {.binding = binding::combine_output});
               },
               [this, layers, side](const PassContext& pass) {
                   const PassPipeline& p = pipelines().combine;
                   vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
                   const VkDescriptorSet set = pass.descriptor_set();
                   vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
                   const std::uint32_t groups = (side + 7) / 8;
                   vkCmdDispatch(pass.cmd, groups, groups, layers);
               });
    board.put(ShadowTexture{combined});
}

void ShadowMaps::create_pipelines(const PipelineInputs& in) {
    using shaders::Variant;
    auto made = std::make_unique<ShadowMapPipelines>(in.context.device());
    PipelineSet& set = made->owned;
    made->shadow = set.layouts(in.frame, first_layer_, {}, VK_SHADER_STAGE_VERTEX_BIT, sizeof(std::uint32_t));  // the layer
    const gpu::ShaderModule vertex = set.module(in.code, Variant::shadow_vert);
    made->shadow.pipeline = set.graphics({made->shadow.layout, vertex.handle(), VK_NULL_HANDLE, false, false,
                                          VK_CULL_MODE_NONE, true, VK_COMPARE_OP_GREATER});
    if (in.scene.has_mask) {
        // Its own layout: the shadow pass's set, then the draw's material.
        made->shadow_masked.layout = set.layout({made->shadow.set_layout, in.material_layout},
                                                VK_SHADER_STAGE_VERTEX_BIT, sizeof(std::uint32_t), "masked shadow");
        const gpu::ShaderModule masked_vertex = set.module(in.code, Variant::shadow_masked_vert);
        const gpu::ShaderModule mask = set.module(in.code, Variant::shadow_mask_frag);
        made->shadow_masked.pipeline = set.graphics(
            {.layout = made->shadow_masked.layout, .vertex = masked_vertex.handle(), .fragment = mask.handle(),
             .colour = false, .specular = false, .cull = VK_CULL_MODE_NONE, .cull_is_dynamic = true,
             .depth_compare = VK_COMPARE_OP_GREATER, .attributes = 0x1Du,  // position, uv0, uv1, colour
             .textures = in.scene.has_textures, .vertex_colors = in.scene.has_vertex_colors});
    }
    made->combine = set.layouts(in.frame, combine_);
    made->combine.pipeline = set.compute(made->combine.layout, in.code, Variant::combine_comp);
    pipelines_ = std::move(made);
}

}  // namespace xilight::render
