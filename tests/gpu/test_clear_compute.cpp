// A graphics pass clears a transient image, a compute pass reads it and
// writes a transient buffer, a transfer pass copies that into a host buffer;
// and a transient image that only transfers touch.
#include "support.hpp"

#include "xilight/graph/graph.hpp"

#include <cstdint>

#include "test_spirv/image_to_buffer.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{8, 8};
constexpr std::uint32_t texels = extent.width * extent.height;
constexpr float clear[4] = {0.25f, 0.5f, 0.75f, 1.0f};

TEST_F(GraphGpuTest, ClearThenComputeThenCopyToTheHost) {
    const VkDeviceSize bytes = texels * 4 * sizeof(float);
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    const Pipeline to_buffer = compute_pipeline(
        device(), image_to_buffer_comp,
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
    Descriptors descriptors(device());
    const VkDescriptorSet set = descriptors.allocate(to_buffer);

    Graph g;
    ImageHandle colour = g.create_image({"cleared", VK_FORMAT_R32G32B32A32_SFLOAT, extent});
    BufferHandle values = g.create_buffer({"values", bytes});
    BufferHandle readback = import_readback(g, host, "readback");
    g.add_pass("clear", PassKind::graphics, [&](PassBuilder& b) {
        colour = b.color_attachment(colour, AttachmentOps::clear_color(clear[0], clear[1], clear[2], clear[3]));
    }, [](const PassContext&) {});  // the load op does the work
    g.add_pass("image_to_buffer", PassKind::compute, [&](PassBuilder& b) {
        b.read(colour, Usage::sampled_compute);
        values = b.write(values, Usage::storage_write_compute);
    }, [&](const PassContext& pass) {
        bind(pass.cmd, to_buffer, set);
        dispatch_over(pass.cmd, extent);
    });
    add_copy_out(g, values, readback, bytes);

    ExecutableGraph executable(graph_device(), std::move(g));
    descriptors.sampled(set, 0, executable.view(colour));
    descriptors.storage_buffer(set, 1, executable.buffer(values));
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });

    ASSERT_EQ(executable.plan().passes.size(), 3u);
    const std::vector<float> result = floats(host);
    for (std::uint32_t i = 0; i < texels; ++i) {
        EXPECT_EQ(result[4 * i + 0], clear[0]) << "texel " << i;
        EXPECT_EQ(result[4 * i + 1], clear[1]) << "texel " << i;
        EXPECT_EQ(result[4 * i + 2], clear[2]) << "texel " << i;
        EXPECT_EQ(result[4 * i + 3], clear[3] + static_cast<float>(i)) << "texel " << i;
    }
}

// Such an image gets no view: a view of an image without a shader or
// attachment usage is invalid (VUID-VkImageViewCreateInfo-image-04441).
TEST_F(GraphGpuTest, TransientImageTouchedOnlyByTransfers) {
    const VkDeviceSize bytes = texels * 4 * sizeof(float);
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    Graph g;
    ImageHandle staging = g.create_image({"staging", VK_FORMAT_R32G32B32A32_SFLOAT, extent});
    BufferHandle readback = import_readback(g, host, "readback");
    g.add_pass("clear", PassKind::transfer, [&](PassBuilder& b) {
        staging = b.write(staging, Usage::transfer_dst);
    }, [&](const PassContext& pass) {
        const VkClearColorValue colour{{clear[0], clear[1], clear[2], clear[3]}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(pass.cmd, pass.image(staging), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
    });
    add_copy_out(g, staging, readback, extent);

    ExecutableGraph executable(graph_device(), std::move(g));
    EXPECT_EQ(executable.view(staging), VK_NULL_HANDLE);
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    const std::vector<float> result = floats(host);
    for (std::uint32_t i = 0; i < 4 * texels; ++i) EXPECT_EQ(result[i], clear[i % 4]) << "float " << i;
}

}  // namespace
}  // namespace xilight::gpu_tests
