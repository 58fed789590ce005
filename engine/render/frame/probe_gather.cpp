// The indirect light where the camera looks, at a quarter of the resolution
// in each direction: gi_surface draws the visible surfaces' positions and
// normals, gi_gather evaluates the probes there, and the forward pass
// interpolates between those samples along each surface
// (shaders/indirect_upsample.glsl). The probes' irradiance is smooth, so
// sixteen times fewer evaluations cost little accuracy.
#include "render/bindings.hpp"
#include "render/frame/probe_gi.hpp"

namespace xilight::render {

namespace {

constexpr std::uint32_t reduction = 4;  // pixels per gathered sample, in each direction

}  // namespace

GatheredIndirect ProbeGi::add_gather(graph::Graph& g, const SceneGeometry& geometry, graph::ImageHandle probe_irradiance,
                                     graph::BufferHandle probe_data) {
    const VkExtent2D low{(size_.x + reduction - 1) / reduction, (size_.y + reduction - 1) / reduction};
    const graph::BufferHandle bvh_nodes = g.import_buffer(in_.buffers.bvh_nodes);
    const graph::BufferHandle bvh_triangles = g.import_buffer(in_.buffers.bvh_triangles);
    const graph::BufferHandle bvh_trees = g.import_buffer(in_.buffers.bvh_trees);
    graph::ImageHandle position = g.create_image({"gi_surface_position", radiance_format, low});
    graph::ImageHandle normal = g.create_image({"gi_surface_normal", radiance_format, low});
    graph::ImageHandle depth = g.create_image({"gi_surface_depth", depth_format, low});
    surface_ = g.add_pass("gi_surface", PassKind::graphics,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read, {.binding = binding::frame});
                   b.read(geometry.vertices, Usage::vertex_input);
                   b.read(geometry.indices, Usage::vertex_input);
                   position = b.color_attachment(position, AttachmentOps::clear_color(0, 0, 0, 0));
                   normal = b.color_attachment(normal, AttachmentOps::clear_color(0, 0, 0, 0));
                   depth = b.depth_attachment(depth, AttachmentOps::clear_depth(1.0f));
               },
               [this, geometry](const PassContext& pass) {
                   drawing_.draw_camera(pass, geometry, pipelines().surface, false);
               });
    GatheredIndirect out{g.create_image({"gi_gathered", radiance_format, low}),
                      g.create_image({"gi_gathered_plane", radiance_format, low})};
    gather_ = g.add_pass("gi_gather", PassKind::compute,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                   b.read(uniforms_, Usage::uniform_read_compute, {.binding = binding::probe_uniforms});
                   b.read(probe_data, Usage::storage_read_compute, {.binding = binding::probe_data});
                   b.read(probe_irradiance, Usage::sampled_compute,
                          {.binding = binding::probe_irradiance, .sampler = samplers_.linear});
                   b.read(bvh_nodes, Usage::storage_read_compute, {.binding = binding::bvh_nodes});
                   b.read(bvh_triangles, Usage::storage_read_compute, {.binding = binding::bvh_triangles});
                   b.read(bvh_trees, Usage::storage_read_compute, {.binding = binding::bvh_trees});
                   b.read(position, Usage::sampled_compute, {.binding = binding::surface_position, .sampler = samplers_.nearest});
                   b.read(normal, Usage::sampled_compute, {.binding = binding::surface_normal, .sampler = samplers_.nearest});
                   out.gathered = b.write(out.gathered, Usage::storage_write_compute, {.binding = binding::gathered_irradiance});
                   out.plane = b.write(out.plane, Usage::storage_write_compute, {.binding = binding::gathered_plane});
               },
               [this, low](const PassContext& pass) {
                   const PassPipeline& p = pipelines().gather;
                   vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
                   const VkDescriptorSet set = pass.descriptor_set();
                   vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
                   vkCmdDispatch(pass.cmd, (low.width + 7) / 8, (low.height + 7) / 8, 1);
               });
    return out;
}

}  // namespace xilight::render
