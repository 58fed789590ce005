// An immutable sampled texture of a glTF material: 8-bit RGBA pixels uploaded
// once, with the whole mip chain made on the GPU, in device-local memory.
#pragma once

#include "gpu/context.hpp"
#include "gpu/image.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace xilight::gpu {

struct TexturePixels {  // what the glTF loader decodes: 8-bit RGBA, rows top to bottom
    std::uint32_t width = 0, height = 0;
    std::span<const std::uint8_t> rgba;  // width * height * 4 bytes
};

class Texture {
public:
    // Uploads `pixels` (sRGB-encoded colour when `srgb`: R8G8B8A8_SRGB, else
    // linear data such as normals or metallic-roughness: R8G8B8A8_UNORM) and
    // makes the full mip chain, floor(log2(max(width, height))) + 1 levels,
    // with linear-filtered vkCmdBlitImage (sRGB levels average in linear
    // space), in one submission it waits for. Every level is left in
    // SHADER_READ_ONLY_OPTIMAL, visible to every later command on the queue.
    // Where the format cannot be blitted with linear filtering (never for
    // these two formats on a conformant device) only level 0 is made:
    // mip_levels() is then 1. The image also allows TRANSFER_SRC (readbacks).
    // Throws std::runtime_error naming `name` when the size is zero or beyond
    // the device's maxImageDimension2D, when `rgba` is not width * height * 4
    // bytes, or when the device cannot sample the format; VulkanError when a
    // Vulkan call fails.
    Texture(const Context& context, const TexturePixels& pixels, bool srgb, const std::string& name);
    Texture(Texture&& other) noexcept = default;
    Texture& operator=(Texture&&) = delete;
    Texture(const Texture&) = delete;

    VkImageView view() const { return image_->view(); }  // all levels
    VkImage handle() const { return image_->handle(); }
    VkFormat format() const { return format_; }
    std::uint32_t mip_levels() const { return mip_levels_; }
    VkExtent2D extent() const { return extent_; }  // of level 0

private:
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    std::uint32_t mip_levels_ = 1;
    std::optional<Image> image_;  // made once the checks pass
};

}  // namespace xilight::gpu
