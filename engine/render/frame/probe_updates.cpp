// The probes' updates as passes of the frame (ProbeGi). gi_direct lights
// every probe ray's captured hit from the light once; then each update is three passes: gi_check (has the last update
// changed anything? it sizes the next dispatches), gi_relight (each ray's
// radiance: its hit's direct light plus what the probes as they stand send
// it, one more bounce) and gi_blend (the rays into each probe's irradiance
// tile). A still frame runs as many updates as the scene may
// need, the ones after convergence dispatching nothing; the viewer runs one
// per frame on probes the renderer keeps from frame to frame (ProbeState). A still frame
// ends with gi_extrapolate, which adds the tail of the updates it did not run
// (shaders/gi_check.comp says when that tail is known well enough).
#include "render/bindings.hpp"
#include "render/frame/probe_gi.hpp"
#include "render/gi_status.hpp"

#include <string>

namespace xilight::render {

namespace {

void bind(const PassContext& pass, const PassPipeline& p) {
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
}

}  // namespace

graph::ImageHandle ProbeGi::add_updates(graph::Graph& g, const SceneGeometry& geometry,
                                        std::optional<graph::ImageHandle> shadow, graph::BufferHandle probe_data) {
    const graph::ImageDesc irradiance_desc{"probe_irradiance", probe_irradiance_format, in_.atlas};
    const graph::BufferDesc status_desc{"probe_status", sizeof(GiStatus)};
    const bool progressive = this->progressive();
    const graph::BufferHandle hits = g.import_buffer(in_.buffers.hits);
    const graph::BufferHandle blend_terms = g.import_buffer(in_.buffers.blend_terms);
    const graph::BufferHandle hit_weights = g.import_buffer(in_.buffers.hit_weights);
    graph::ImageHandle irradiance, change;
    graph::BufferHandle status;
    if (progressive) {
        // Kept from frame to frame, and from graph to graph: every frame adds a bounce.
        irradiance = g.import_image(*in_.irradiance);
        status = g.import_buffer(*in_.status);
    } else {
        irradiance = g.create_image(irradiance_desc);
        change = g.create_image({"probe_irradiance_change", probe_irradiance_format, irradiance_desc.extent});
        status = g.create_buffer(status_desc);
        g.add_pass("gi_clear", PassKind::transfer,
                   [&](PassBuilder& b) {
                       irradiance = b.write(irradiance, Usage::transfer_dst);
                       status = b.write(status, Usage::transfer_dst);
                   },
                   [irradiance, status](const PassContext& pass) {
                       const VkClearColorValue zero{};
                       const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                       vkCmdClearColorImage(pass.cmd, pass.image(irradiance), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                            &zero, 1, &all);
                       vkCmdFillBuffer(pass.cmd, pass.buffer(status), 0, VK_WHOLE_SIZE, 0);
                   });
    }
    const VkDeviceSize per_ray = VkDeviceSize{in_.probes} * in_.rays * sizeof(glm::vec4);
    graph::BufferHandle radiance = g.create_buffer({"probe_radiance", per_ray});
    graph::BufferHandle direct = g.create_buffer({"probe_direct", per_ray});
    const std::uint32_t probes = in_.probes;
    direct_ = g.add_pass("gi_direct", PassKind::compute,
               [&](PassBuilder& b) {
                   b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                   b.read(uniforms_, Usage::uniform_read_compute, {.binding = binding::probe_uniforms});
                   if (shadow) {
                       b.read(*shadow, Usage::sampled_compute, {.binding = binding::shadow, .sampler = samplers_.nearest});
                   }
                   b.read(probe_data, Usage::storage_read_compute, {.binding = binding::probe_data});
                   b.read(hits, Usage::storage_read_compute, {.binding = binding::probe_hits});
                   direct = b.write(direct, Usage::storage_write_compute, {.binding = binding::probe_direct});
               },
               [this, probes](const PassContext& pass) {
                   bind(pass, pipelines().direct);
                   vkCmdDispatch(pass.cmd, probes, 1, 1);
               });
    const std::uint32_t updates = progressive ? 1 : in_.max_updates;
    for (std::uint32_t k = 1; k <= updates; ++k) {
        const std::string n = std::to_string(k);
        const graph::PassHandle check = g.add_pass("gi_check_" + n, PassKind::compute,
                   [&](PassBuilder& b) {
                       b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                       b.read(uniforms_, Usage::uniform_read_compute, {.binding = binding::probe_uniforms});
                       status = b.write(status, Usage::storage_read_write_compute, {.binding = binding::gi_status});
                   },
                   [this](const PassContext& pass) {
                       bind(pass, pipelines().check);
                       vkCmdDispatch(pass.cmd, 1, 1, 1);
                   });
        const graph::PassHandle relight = g.add_pass("gi_relight_" + n, PassKind::compute,
                   [&](PassBuilder& b) {
                       b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                       b.read(uniforms_, Usage::uniform_read_compute, {.binding = binding::probe_uniforms});
                       b.read(irradiance, Usage::sampled_compute,
                              {.binding = binding::probe_irradiance, .sampler = samplers_.linear});
                       b.read(hits, Usage::storage_read_compute, {.binding = binding::probe_hits});
                       b.read(hit_weights, Usage::storage_read_compute, {.binding = binding::probe_hit_weights});
                       b.read(direct, Usage::storage_read_compute, {.binding = binding::probe_direct});
                       b.read(status, Usage::indirect_read);
                       radiance = b.write(radiance, Usage::storage_write_compute, {.binding = binding::probe_radiance});
                   },
                   [this, status](const PassContext& pass) {
                       bind(pass, pipelines().relight);
                       vkCmdDispatchIndirect(pass.cmd, pass.buffer(status), relight_groups_offset);
                   });
        const graph::PassHandle blend = g.add_pass("gi_blend_" + n, PassKind::compute,
                   [&](PassBuilder& b) {
                       b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                       b.read(uniforms_, Usage::uniform_read_compute, {.binding = binding::probe_uniforms});
                       b.read(probe_data, Usage::storage_read_compute, {.binding = binding::probe_data});
                       b.read(blend_terms, Usage::storage_read_compute, {.binding = binding::probe_blend_terms});
                       b.read(radiance, Usage::storage_read_compute, {.binding = binding::probe_radiance});
                       b.read(status, Usage::indirect_read);
                       status = b.write(status, Usage::storage_read_write_compute, {.binding = binding::gi_status});
                       irradiance = b.write(irradiance, Usage::storage_read_write_compute,
                                            {.binding = binding::probe_irradiance_out});
                       if (!progressive) {
                           change = b.write(change, Usage::storage_write_compute,
                                            {.binding = binding::probe_irradiance_change});
                       }
                   },
                   [this, status](const PassContext& pass) {
                       bind(pass, pipelines().blend);
                       vkCmdDispatchIndirect(pass.cmd, pass.buffer(status), blend_groups_offset);
                   });
        // Every update's passes share the first one's pipelines.
        if (k == 1) {
            check_ = check;
            relight_ = relight;
            blend_ = blend;
        }
    }
    if (!progressive) {
        extrapolate_ = g.add_pass("gi_extrapolate", PassKind::compute,
                   [&](PassBuilder& b) {
                       b.read(geometry.uniforms, Usage::uniform_read_compute, {.binding = binding::frame});
                       b.read(uniforms_, Usage::uniform_read_compute, {.binding = binding::probe_uniforms});
                       b.read(probe_data, Usage::storage_read_compute, {.binding = binding::probe_data});
                       b.read(status, Usage::storage_read_compute, {.binding = binding::gi_status});
                       b.read(change, Usage::storage_read_compute, {.binding = binding::probe_irradiance_change});
                       irradiance = b.write(irradiance, Usage::storage_read_write_compute,
                                            {.binding = binding::probe_irradiance_out});
                   },
                   [this, probes](const PassContext& pass) {
                       bind(pass, pipelines().extrapolate);
                       vkCmdDispatch(pass.cmd, probes, 1, 1);
                   });
    }
    // What the updates did, for --stats and the viewer's panel.
    graph::BufferHandle report = g.import_buffer(in_.report);
    g.add_pass("gi_report", PassKind::transfer,
               [&](PassBuilder& b) {
                   b.read(status, Usage::transfer_src);
                   report = b.write(report, Usage::transfer_dst);
               },
               [status, report](const PassContext& pass) {
                   const VkBufferCopy region{0, 0, sizeof(GiStatus)};
                   vkCmdCopyBuffer(pass.cmd, pass.buffer(status), pass.buffer(report), 1, &region);
               });
    return irradiance;
}

}  // namespace xilight::render
