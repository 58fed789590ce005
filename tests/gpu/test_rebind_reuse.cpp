// rebind() onto an image that reuses the handle value of a destroyed one (as
// a recreated swapchain may): the graph must not hand out the views it made
// of the old image, nor leave descriptor sets pointing at them. Drivers
// reuse handle values (lavapipe's are pointers) but the validation layers
// wrap every handle in a unique one, so this runs without them and skips
// when the device does not reuse the value.
#include "support.hpp"

#include "xilight/graph/graph.hpp"
#include "no_device.hpp"

#include <cstdint>
#include <memory>
#include <vector>

#include "test_spirv/fill_layer.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{8, 8};
constexpr std::uint32_t texels = extent.width * extent.height;
constexpr VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

TEST(RebindReuse, ARecreatedImageWithTheSameHandleGetsViewsAndDescriptorsOfItsOwn) {
    std::unique_ptr<gpu::Context> context;
    try {
        context = std::make_unique<gpu::Context>(gpu::ContextOptions{});
    } catch (const std::exception& e) {
        XILIGHT_NO_DEVICE(e.what());
    }
    gpu::Buffer host = readback_buffer(*context, 2 * texels * sizeof(float), "readback");
    auto image = std::make_unique<Image>(*context, VK_FORMAT_R32_SFLOAT, extent, usage, 2);
    const VkImage first_handle = image->image();

    const Pipeline* fill = nullptr;
    float frame_value = 0.0f;
    ImportedImage import;
    import.desc = {.name = "engine_layers", .format = VK_FORMAT_R32_SFLOAT, .extent = extent, .array_layers = 2};
    import.image = image->image();  // no view: the graph makes the one of layer 1
    Graph g;
    ImageHandle layers = g.import_image(import);
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    g.add_pass("fill_layer_1", PassKind::compute, [&](PassBuilder& b) {
        layers = b.write(layers, Usage::storage_write_compute, {.range = Subresources::layer(1), .binding = 0});
    }, [&](const PassContext& pass) {
        Params params;
        params.color[0] = frame_value;
        params.depth = 1.0f;  // fill_layer.comp: 1000 * depth + color.x + texel index
        bind(pass.cmd, *fill, pass.descriptor_set(), params);
        dispatch_over(pass.cmd, extent);
    });
    add_copy_out(g, layers, readback, extent, 2);
    ExecutableGraph executable(context->graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(context->device(), fill_layer_comp, executable.set_layout("fill_layer_1"));
    fill = &pipeline;

    auto expect_layer_1 = [&](float value, const char* when) {
        const std::vector<float> result = floats(host);
        std::uint32_t wrong = 0;
        for (std::uint32_t i = 0; i < texels; ++i) wrong += result[texels + i] == 1000.0f + value + static_cast<float>(i) ? 0 : 1;
        EXPECT_EQ(wrong, 0u) << when << ": layer 1 starts with " << result[texels];
    };
    context->submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    expect_layer_1(0.0f, "the first image");

    image.reset();  // the engine destroys its image (the frame has finished) ...
    image = std::make_unique<Image>(*context, VK_FORMAT_R32_SFLOAT, extent, usage, 2);  // ... and makes another
    if (image->image() != first_handle) GTEST_SKIP() << "the device did not reuse the handle value: nothing to test";
    executable.rebind(layers, image->image(), VK_NULL_HANDLE);
    frame_value = 5.0f;
    context->submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    expect_layer_1(5.0f, "the recreated image");
}

}  // namespace
}  // namespace xilight::gpu_tests
