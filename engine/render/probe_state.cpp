#include "render/probe_state.hpp"

#include "xilight/graph/executable.hpp"

namespace xilight::render {

using graph::Usage;

ProbeState::ProbeState(const gpu::Context& context, VkExtent2D atlas, VkFormat format, VkDeviceSize status_bytes)
    : irradiance_(context, format, atlas,
                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                  "probe irradiance"),
      status_(context, status_bytes,
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                  VK_BUFFER_USAGE_TRANSFER_DST_BIT,
              "probe status") {
    graph::Graph g;
    graph::ImageHandle irradiance = import_irradiance(g);
    graph::BufferHandle status = import_status(g);
    g.add_pass("gi_clear", graph::PassKind::transfer,
               [&](graph::PassBuilder& b) {
                   irradiance = b.write(irradiance, Usage::transfer_dst);
                   status = b.write(status, Usage::transfer_dst);
               },
               [irradiance, status](const graph::PassContext& pass) {
                   const VkClearColorValue zero{};
                   const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                   vkCmdClearColorImage(pass.cmd, pass.image(irradiance), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero,
                                        1, &all);
                   vkCmdFillBuffer(pass.cmd, pass.buffer(status), 0, VK_WHOLE_SIZE, 0);
               });
    graph::ExecutableGraph clear(context.graph_device(), std::move(g), {.timestamps = false});
    context.submit_and_wait([&](VkCommandBuffer cmd) { clear.record(cmd); });
}

graph::ImageHandle ProbeState::import_irradiance(graph::Graph& g) {
    return g.import_image({.desc = {"probe_irradiance", irradiance_.format(), irradiance_.extent()},
                           .image = irradiance_.handle(),
                           .view = irradiance_.view(),
                           .tracked = &irradiance_state_});
}

graph::BufferHandle ProbeState::import_status(graph::Graph& g) {
    return g.import_buffer({.desc = {"probe_status", status_.size()}, .buffer = status_.handle(), .tracked = &status_state_});
}

}  // namespace xilight::render
