// Textures of glTF materials on a device: the upload, the mip chain the
// blits make (read back level by level), sRGB levels averaged in linear
// space, sampling in a later submission, samplers, and the sizes refused.
#include "support.hpp"

#include "gpu/sampler.hpp"
#include "gpu/texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_spirv/image_to_buffer.comp.h"

namespace xilight::gpu_tests {
namespace {

constexpr VkExtent2D size{64, 32};  // not square: a width/height swap fails the copies and the comparisons

VkExtent2D level_extent(VkExtent2D extent, std::uint32_t level) {
    return {std::max(1u, extent.width >> level), std::max(1u, extent.height >> level)};
}

// The texels of `levels` of a texture, RGBA8, tightly packed, one vector a level.
std::vector<std::vector<std::uint8_t>> read_levels(const gpu::Context& context, const gpu::Texture& texture,
                                                   const std::vector<std::uint32_t>& levels) {
    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize bytes = 0;
    for (std::uint32_t level : levels) {
        const VkExtent2D e = level_extent(texture.extent(), level);
        regions.push_back({.bufferOffset = bytes,
                           .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1},
                           .imageExtent = {e.width, e.height, 1}});
        bytes += VkDeviceSize{e.width} * e.height * 4;
    }
    gpu::Buffer host = readback_buffer(context, bytes, "texture levels");
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        // The texture's own last barrier made every level visible to all later commands.
        const VkImageMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                            .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                            .dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT,
                                            .dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT,
                                            .oldLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                            .newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                            .image = texture.handle(),
                                            .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, texture.mip_levels(), 0, 1}};
        const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                          .imageMemoryBarrierCount = 1,
                                          .pImageMemoryBarriers = &barrier};
        vkCmdPipelineBarrier2(cmd, &dependency);
        vkCmdCopyImageToBuffer(cmd, texture.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, host.handle(),
                               static_cast<std::uint32_t>(regions.size()), regions.data());
        transfer_to_host_barrier(cmd, host.handle());
    });
    std::vector<std::vector<std::uint8_t>> texels;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const VkExtent2D e = level_extent(texture.extent(), levels[i]);
        const auto* first = static_cast<const std::uint8_t*>(host.mapped()) + regions[i].bufferOffset;
        texels.emplace_back(first, first + std::size_t{e.width} * e.height * 4);
    }
    return texels;
}

// Distinct in every channel and position: x, y, a product and a diagonal.
std::vector<std::uint8_t> gradient_pixels(VkExtent2D extent) {
    std::vector<std::uint8_t> rgba;
    for (std::uint32_t y = 0; y < extent.height; ++y) {
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            rgba.push_back(static_cast<std::uint8_t>(x * 4));
            rgba.push_back(static_cast<std::uint8_t>(y * 8));
            rgba.push_back(static_cast<std::uint8_t>((x * y * 7) % 256));
            rgba.push_back(static_cast<std::uint8_t>(255 - x - y));
        }
    }
    return rgba;
}

// Black and white alternating texel by texel, opaque: every 2x2 block is half white.
std::vector<std::uint8_t> checker_pixels(VkExtent2D extent) {
    std::vector<std::uint8_t> rgba;
    for (std::uint32_t y = 0; y < extent.height; ++y) {
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            const std::uint8_t v = (x + y) % 2 ? 255 : 0;
            rgba.insert(rgba.end(), {v, v, v, 255});
        }
    }
    return rgba;
}

// Channel c of level `level` texel (x, y) as the mean of the level-0 block it
// covers (extents of powers of two: 2^level texels a side until a side is 1).
double block_mean(const std::vector<std::uint8_t>& rgba, VkExtent2D extent, std::uint32_t level, std::uint32_t x,
                  std::uint32_t y, int c) {
    const VkExtent2D e = level_extent(extent, level);
    const std::uint32_t w = extent.width / e.width, h = extent.height / e.height;
    double sum = 0.0;
    for (std::uint32_t by = y * h; by < (y + 1) * h; ++by)
        for (std::uint32_t bx = x * w; bx < (x + 1) * w; ++bx) sum += rgba[4 * (bx + by * extent.width) + c];
    return sum / (w * h);
}

// The largest difference between a level read back and the block means of level 0.
double largest_error(const std::vector<std::uint8_t>& level_texels, const std::vector<std::uint8_t>& rgba,
                     VkExtent2D extent, std::uint32_t level) {
    const VkExtent2D e = level_extent(extent, level);
    double worst = 0.0;
    for (std::uint32_t y = 0; y < e.height; ++y)
        for (std::uint32_t x = 0; x < e.width; ++x)
            for (int c = 0; c < 4; ++c)
                worst = std::max(worst, std::abs(level_texels[4 * (x + y * e.width) + c] -
                                                 block_mean(rgba, extent, level, x, y, c)));
    return worst;
}

TEST_F(GraphGpuTest, TextureMipChainAveragesTheImageLevelByLevel) {
    const std::vector<std::uint8_t> rgba = gradient_pixels(size);
    const gpu::Texture texture(context(), {size.width, size.height, rgba}, false, "gradient");
    EXPECT_EQ(texture.format(), VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_EQ(texture.extent().width, 64u);
    EXPECT_EQ(texture.extent().height, 32u);
    ASSERT_EQ(texture.mip_levels(), 7u) << "floor(log2(max(64, 32))) + 1: 64x32 down to 1x1";

    constexpr std::uint32_t middle = 3, last = 6;  // 8x4 and 1x1
    const auto levels = read_levels(context(), texture, {0, middle, last});
    EXPECT_TRUE(levels[0] == rgba) << "level 0 is the upload, byte for byte";

    // The extents halve exactly down to 1x1, so each blit texel is the mean
    // of a 2x2 block (2x1 at the last) of the level above, rounded to 8 bits:
    // an error of at most 1/255 per blit (rounding, or truncation), which
    // later means average rather than grow. Level 3 is 3 blits from level 0,
    // level 6 is 6.
    const double middle_error = largest_error(levels[1], rgba, size, middle);
    const double last_error = largest_error(levels[2], rgba, size, last);
    std::cout << "largest error in 8-bit steps: level 3 " << middle_error << ", level 6 " << last_error << "\n";
    EXPECT_LE(middle_error, 3.0);
    EXPECT_LE(last_error, 6.0);
}

TEST_F(GraphGpuTest, SrgbTextureLevelsAverageInLinearSpace) {
    const std::vector<std::uint8_t> rgba = checker_pixels(size);
    const gpu::Texture srgb(context(), {size.width, size.height, rgba}, true, "checker sRGB");
    const gpu::Texture unorm(context(), {size.width, size.height, rgba}, false, "checker linear");
    EXPECT_EQ(srgb.format(), VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_EQ(srgb.mip_levels(), 7u);
    ASSERT_EQ(unorm.mip_levels(), 7u);
    const auto s = read_levels(context(), srgb, {0, 1, 3, 6});
    const auto u = read_levels(context(), unorm, {0, 1, 3, 6});
    EXPECT_TRUE(s[0] == rgba) << "sRGB level 0 is the upload, byte for byte (copies do not convert)";
    EXPECT_TRUE(u[0] == rgba);

    // Half black, half white is 0.5 in linear light: sRGB-encoded 187.5/255,
    // so 187 or 188. Each later level averages equal texels, which decode and
    // re-encode to themselves up to 1/255 at the precision of the
    // conversion, hence 186..190 at every level. Averaging the encoded values
    // (a filter in sRGB space, wrong) gives 127 or 128, as UNORM must.
    for (std::size_t i = 1; i < s.size(); ++i) {
        for (std::size_t t = 0; t < s[i].size(); t += 4) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(s[i][t + c], 188, 2) << "sRGB level " << i << " texel " << t / 4 << " channel " << c;
                ASSERT_NEAR(u[i][t + c], 127.5, 1.5) << "UNORM level " << i << " texel " << t / 4 << " channel " << c;
            }
            ASSERT_NEAR(s[i][t + 3], 255, 1) << "alpha is linear in sRGB formats too";
            ASSERT_NEAR(u[i][t + 3], 255, 1);
        }
    }
    std::cout << "1x1 level of the checker: sRGB " << int{s[3][0]} << ", UNORM " << int{u[3][0]} << "\n";
}

TEST_F(GraphGpuTest, TextureLevelCountsOfOddAndSingleTexelSizes) {
    for (const VkExtent2D e : {VkExtent2D{1, 1}, VkExtent2D{5, 3}, VkExtent2D{1, 17}, VkExtent2D{100, 7}}) {
        const std::vector<std::uint8_t> rgba = gradient_pixels(e);
        const gpu::Texture texture(context(), {e.width, e.height, rgba}, true, "odd");
        const auto expected = static_cast<std::uint32_t>(std::floor(std::log2(std::max(e.width, e.height)))) + 1;
        EXPECT_EQ(texture.mip_levels(), expected) << e.width << "x" << e.height;
        const auto levels = read_levels(context(), texture, {0, texture.mip_levels() - 1});
        EXPECT_TRUE(levels[0] == rgba) << e.width << "x" << e.height;
        EXPECT_EQ(levels[1].size(), 4u) << "the last level is 1x1";
    }
}

TEST_F(GraphGpuTest, TextureIsSampledInALaterSubmissionWithoutBarriers) {
    const std::vector<std::uint8_t> rgba = gradient_pixels(size);
    const gpu::Texture texture(context(), {size.width, size.height, rgba}, false, "sampled");
    const gpu::Sampler sampler(context(), gpu::SamplerSettings{}, "trilinear");
    const Pipeline pipeline = compute_pipeline(
        device(), image_to_buffer_comp, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
    const VkDeviceSize bytes = VkDeviceSize{size.width} * size.height * 4 * sizeof(float);
    gpu::Buffer values(context(), bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "values");
    Descriptors descriptors(device());
    const VkDescriptorSet set = descriptors.allocate(pipeline);
    const VkDescriptorImageInfo image{sampler.handle(), texture.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                     .dstSet = set,
                                     .dstBinding = 0,
                                     .descriptorCount = 1,
                                     .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                     .pImageInfo = &image};
    vkUpdateDescriptorSets(device(), 1, &write, 0, nullptr);
    descriptors.storage_buffer(set, 1, values.handle());
    context().submit_and_wait([&](VkCommandBuffer cmd) {
        bind(cmd, pipeline, set);
        dispatch_over(cmd, size);
        const VkBufferMemoryBarrier2 to_host{.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                             .srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                             .srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                             .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                             .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT,
                                             .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                             .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                             .buffer = values.handle(),
                                             .size = VK_WHOLE_SIZE};
        const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                          .bufferMemoryBarrierCount = 1,
                                          .pBufferMemoryBarriers = &to_host};
        vkCmdPipelineBarrier2(cmd, &dependency);
    });
    const std::vector<float> texels = floats(values);
    std::uint32_t wrong = 0;
    for (std::size_t i = 0; i < rgba.size(); ++i) {
        const float tag = i % 4 == 3 ? static_cast<float>(i / 4) : 0.0f;  // the shader adds the index to .a
        wrong += std::abs(texels[i] - tag - rgba[i] / 255.0f) < 1e-4f ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0u) << "texel 1 red: " << texels[4] << ", uploaded " << int{rgba[4]} << "/255";
}

TEST_F(GraphGpuTest, SamplersOfEveryGltfFilterAndWrapAreValid) {
    std::vector<gpu::Sampler> samplers;
    for (int min : {9728, 9729, 9984, 9985, 9986, 9987})
        for (int wrap : {33071, 33648, 10497})
            samplers.emplace_back(context(), gpu::sampler_settings_from_gltf(9728, min, wrap, 10497), "gltf sampler");
    EXPECT_EQ(samplers.size(), 18u);
    EXPECT_NE(samplers.front().handle(), VK_NULL_HANDLE);
    EXPECT_FALSE(samplers.front().settings().mipmaps);
}

std::string refusal(const gpu::Context& context, std::uint32_t width, std::uint32_t height,
                    std::size_t bytes, const std::string& name) {
    const std::vector<std::uint8_t> rgba(bytes, 0x80);
    try {
        const gpu::Texture texture(context, {width, height, rgba}, true, name);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST_F(GraphGpuTest, TexturesOfNoOrTooManyTexelsAreRefusedByName) {
    const std::uint32_t too_wide = context().max_image_dimension() + 1;
    const std::string wide = refusal(context(), too_wide, 1, std::size_t{too_wide} * 4, "huge_albedo.png");
    EXPECT_NE(wide.find("huge_albedo.png"), std::string::npos) << wide;
    EXPECT_NE(wide.find(std::to_string(context().max_image_dimension())), std::string::npos) << wide;
    const std::string tall = refusal(context(), 1, too_wide, std::size_t{too_wide} * 4, "tall_normal");
    EXPECT_NE(tall.find("tall_normal"), std::string::npos) << tall;
    const std::string empty = refusal(context(), 0, 16, 0, "empty_roughness");
    EXPECT_NE(empty.find("empty_roughness"), std::string::npos) << empty;
    const std::string short_pixels = refusal(context(), 4, 4, 63, "short_pixels");
    EXPECT_NE(short_pixels.find("short_pixels"), std::string::npos) << short_pixels;
    EXPECT_NE(short_pixels.find("63"), std::string::npos) << short_pixels;
}

}  // namespace
}  // namespace xilight::gpu_tests
