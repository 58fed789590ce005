// An image the engine owns, imported with the state the engine left it in
// and handed back in the state the engine asked for.
#include "support.hpp"

#include "xilight/graph/debug.hpp"
#include "xilight/graph/graph.hpp"

#include <cstdint>

#include "test_spirv/add_coords.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{16, 16};
constexpr VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkDeviceSize bytes = extent.width * extent.height * 4 * sizeof(float);

// Outside the graph: UNDEFINED -> TRANSFER_DST_OPTIMAL, then a clear, which
// leaves the image in state_after(Usage::transfer_dst).
void clear_outside_the_graph(const gpu::Context& context, const Image& image, float value) {
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImageMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                            .srcStageMask = VK_PIPELINE_STAGE_2_NONE,
                                            .dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                            .dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                            .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                            .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                            .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                            .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                            .image = image.image(),
                                            .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
        const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                                          .imageMemoryBarrierCount = 1,
                                          .pImageMemoryBarriers = &barrier};
        vkCmdPipelineBarrier2(cmd, &dependency);
        const VkClearColorValue colour{{value, value, value, value}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cmd, image.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
    });
}

// Outside the graph again: the image is in TRANSFER_SRC_OPTIMAL with the
// graph's writes visible to transfers, so the copy needs no barrier first.
std::vector<float> read_outside_the_graph(const gpu::Context& context, const Image& image) {
    gpu::Buffer host = readback_buffer(context, bytes, "engine readback");
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        copy_image_to_buffer(cmd, image.image(), extent, host.handle());
        transfer_to_host_barrier(cmd, host.handle());
    });
    return floats(host);
}

// image[x, y] must be initial + (x, y, 0, 1).
void expect_coordinates_added(const std::vector<float>& texels, float initial) {
    for (std::uint32_t y = 0; y < extent.height; ++y) {
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            const float* t = &texels[4 * (x + y * extent.width)];
            EXPECT_EQ(t[0], initial + static_cast<float>(x)) << "at " << x << "," << y;
            EXPECT_EQ(t[1], initial + static_cast<float>(y)) << "at " << x << "," << y;
            EXPECT_EQ(t[2], initial) << "at " << x << "," << y;
            EXPECT_EQ(t[3], initial + 1.0f) << "at " << x << "," << y;
        }
    }
}

TEST_F(GraphGpuTest, ImportedImageGoesFromItsInitialToItsFinalState) {
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    const Image first(context(), format, extent, usage);
    const Image second(context(), format, extent, usage);
    clear_outside_the_graph(context(), first, 10.0f);
    clear_outside_the_graph(context(), second, 100.0f);

    const Pipeline add = compute_pipeline(device(), add_coords_comp, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
    Descriptors descriptors(device());
    const VkDescriptorSet first_set = descriptors.allocate(add);
    const VkDescriptorSet second_set = descriptors.allocate(add);
    descriptors.storage_image(first_set, 0, first.view());
    descriptors.storage_image(second_set, 0, second.view());
    VkDescriptorSet bound = first_set;

    // Filled member by member: GCC 12 warns falsely about the std::string of
    // a designated-initializer temporary.
    ImportedImage engine_import;
    engine_import.desc = {"engine_image", format, extent};
    engine_import.image = first.image();
    engine_import.view = first.view();
    engine_import.initial = state_after(Usage::transfer_dst);  // what clear_outside_the_graph left
    engine_import.final = state_after(Usage::transfer_src);    // what read_outside_the_graph needs
    Graph g;
    ImageHandle engine = g.import_image(engine_import);
    g.add_pass("add_coords", PassKind::compute, [&](PassBuilder& b) {
        engine = b.write(engine, Usage::storage_read_write_compute);
    }, [&](const PassContext& pass) {
        bind(pass.cmd, add, bound);
        dispatch_over(pass.cmd, extent);
    });
    ExecutableGraph executable(graph_device(), std::move(g));
    EXPECT_EQ(barrier_plan_text(executable.graph(), executable.plan()),
              "pass 'add_coords' (compute)\n"
              "  image 'engine_image' TRANSFER_DST_OPTIMAL -> GENERAL | src ALL_TRANSFER TRANSFER_WRITE"
              " | dst COMPUTE_SHADER SHADER_STORAGE_READ|SHADER_STORAGE_WRITE\n"
              "after the graph\n"
              "  image 'engine_image' GENERAL -> TRANSFER_SRC_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
              " | dst ALL_TRANSFER TRANSFER_READ\n");

    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    expect_coordinates_added(read_outside_the_graph(context(), first), 10.0f);

    // The same compiled graph on another engine image in the same state.
    executable.rebind(engine, second.image(), second.view());
    bound = second_set;
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    expect_coordinates_added(read_outside_the_graph(context(), second), 100.0f);
    expect_coordinates_added(read_outside_the_graph(context(), first), 10.0f);  // untouched the second time
}

}  // namespace
}  // namespace xilight::gpu_tests
