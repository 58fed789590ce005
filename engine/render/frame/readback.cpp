#include "render/frame/readback.hpp"

#include "render/frame/forward_shading.hpp"

namespace xilight::render {

void Readback::add_passes(graph::Graph& g, FrameBlackboard& board) {
    const graph::ImageHandle radiance = frame_radiance(board, "the readback");
    graph::BufferHandle readback = g.import_buffer(target_);
    g.add_pass("readback", graph::PassKind::transfer,
               [&](graph::PassBuilder& b) {
                   b.read(radiance, Usage::transfer_src);
                   readback = b.write(readback, Usage::transfer_dst);
               },
               [this, radiance, readback](const graph::PassContext& pass) {
                   const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                                  .imageExtent = {size_.x, size_.y, 1}};
                   vkCmdCopyImageToBuffer(pass.cmd, pass.image(radiance), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                          pass.buffer(readback), 1, &region);
               });
}

}  // namespace xilight::render
