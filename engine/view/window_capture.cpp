#include "view/window_capture.hpp"

#include "image/image_io.hpp"

#include <vector>

namespace xilight::view {

WindowCapture::WindowCapture(const gpu::Context& context, glm::uvec2 size, VkFormat format)
    : size_(size),
      bgra_(format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM),
      buffer_(context, VkDeviceSize{size.x} * size.y * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "window capture") {}

void WindowCapture::add(graph::Graph& g, graph::ImageHandle target) {
    graph::BufferHandle copy = g.import_buffer({.desc = {"window_capture", buffer_.size()},
                                                .buffer = buffer_.handle(),
                                                .final = graph::state_after(graph::Usage::host_read)});
    g.add_pass("capture", graph::PassKind::transfer,
               [&](graph::PassBuilder& b) {
                   b.read(target, graph::Usage::transfer_src);
                   copy = b.write(copy, graph::Usage::transfer_dst);
               },
               [this, target, copy](const graph::PassContext& pass) {
                   const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                                  .imageExtent = {size_.x, size_.y, 1}};
                   vkCmdCopyImageToBuffer(pass.cmd, pass.image(target), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                          pass.buffer(copy), 1, &region);
               });
}

void WindowCapture::write(const std::filesystem::path& file) const {
    const auto* bytes = static_cast<const std::uint8_t*>(buffer_.mapped());
    std::vector<float> rgba(std::size_t{size_.x} * size_.y * 4);
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c) rgba[i + c] = image::srgb_decode(bytes[i + (bgra_ ? 2 - c : c)]);
        rgba[i + 3] = 1.0f;
    }
    image::write_image(file, size_, rgba);
}

}  // namespace xilight::view
