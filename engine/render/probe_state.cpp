#include "render/probe_state.hpp"

#include "xilight/graph/executable.hpp"

#include <optional>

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
    clear(context, true);
}

void ProbeState::restart(const gpu::Context& context) { clear(context, false); }

void ProbeState::clear(const gpu::Context& context, bool irradiance) {
    graph::Graph g;
    std::optional<graph::ImageHandle> image;
    if (irradiance) image = g.import_image(this->irradiance());
    graph::BufferHandle status = g.import_buffer(this->status());
    g.add_pass(irradiance ? "gi_clear" : "gi_restart", graph::PassKind::transfer,
               [&](graph::PassBuilder& b) {
                   if (image) image = b.write(*image, Usage::transfer_dst);
                   status = b.write(status, Usage::transfer_dst);
               },
               [image, status](const graph::PassContext& pass) {
                   if (image) {
                       const VkClearColorValue zero{};
                       const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                       vkCmdClearColorImage(pass.cmd, pass.image(*image), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero,
                                            1, &all);
                   }
                   vkCmdFillBuffer(pass.cmd, pass.buffer(status), 0, VK_WHOLE_SIZE, 0);
               });
    graph::ExecutableGraph run(context.graph_device(), std::move(g), {.timestamps = false});
    context.submit_and_wait([&](VkCommandBuffer cmd) { run.record(cmd); });
}

graph::ImportedImage ProbeState::irradiance() {
    return {.desc = {"probe_irradiance", irradiance_.format(), irradiance_.extent()},
            .image = irradiance_.handle(),
            .view = irradiance_.view(),
            .tracked = &irradiance_state_};
}

graph::ImportedBuffer ProbeState::status() {
    return {.desc = {"probe_status", status_.size()}, .buffer = status_.handle(), .tracked = &status_state_};
}

}  // namespace xilight::render
