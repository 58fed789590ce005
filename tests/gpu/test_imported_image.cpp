// An image the engine owns, imported with the state the engine left it in
// and handed back in the state the engine asked for.
#include "support.hpp"

#include "xilight/graph/debug.hpp"
#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <vector>

#include "test_spirv/add_coords.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{16, 16};
constexpr VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkDeviceSize bytes = extent.width * extent.height * 4 * sizeof(float);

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

// Cleared outside the graph before, read outside it after.
ImportedImage engine_import_of(const Image& image) {
    // Filled member by member: GCC 12 warns falsely about the std::string of
    // a designated-initializer temporary.
    ImportedImage engine_import;
    engine_import.desc = {"engine_image", format, extent};
    engine_import.image = image.image();
    engine_import.view = image.view();
    engine_import.initial = state_after(Usage::transfer_dst);  // what clear_outside_the_graph left
    engine_import.final = state_after(Usage::transfer_src);    // what read_outside_the_graph needs
    return engine_import;
}

constexpr VkImageUsageFlags engine_usage =
    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

TEST_F(GraphGpuTest, ImportedImageGoesFromItsInitialToItsFinalState) {
    const Image first(context(), format, extent, engine_usage);
    const Image second(context(), format, extent, engine_usage);
    clear_outside_the_graph(context(), first, 10.0f);
    clear_outside_the_graph(context(), second, 100.0f);

    const Pipeline add = compute_pipeline(device(), add_coords_comp, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
    Descriptors descriptors(device());
    const VkDescriptorSet first_set = descriptors.allocate(add);
    const VkDescriptorSet second_set = descriptors.allocate(add);
    descriptors.storage_image(first_set, 0, first.view());
    descriptors.storage_image(second_set, 0, second.view());
    VkDescriptorSet bound = first_set;

    Graph g;
    ImageHandle engine = g.import_image(engine_import_of(first));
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
    expect_coordinates_added(read_outside_the_graph(context(), first), extent, 10.0f);

    // The same compiled graph on another engine image in the same state.
    executable.rebind(engine, second.image(), second.view());
    bound = second_set;
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    expect_coordinates_added(read_outside_the_graph(context(), second), extent, 100.0f);
    expect_coordinates_added(read_outside_the_graph(context(), first), extent, 10.0f);  // untouched the second time
}

// The graph's own descriptor sets follow a rebind: the pass binds
// pass.descriptor_set() and never needs to know which image is behind it.
TEST_F(GraphGpuTest, RebindingAnImportRewritesTheGraphsDescriptorSet) {
    const Image first(context(), format, extent, engine_usage);
    const Image second(context(), format, extent, engine_usage);
    clear_outside_the_graph(context(), first, 10.0f);
    clear_outside_the_graph(context(), second, 100.0f);
    const Pipeline* add = nullptr;
    Graph g;
    ImageHandle engine = g.import_image(engine_import_of(first));
    std::vector<VkDescriptorSet> sets;
    g.add_pass("add_coords", PassKind::compute, [&](PassBuilder& b) {
        engine = b.write(engine, Usage::storage_read_write_compute, {.binding = 0});
    }, [&](const PassContext& pass) {
        sets.push_back(pass.descriptor_set());
        bind(pass.cmd, *add, pass.descriptor_set());
        dispatch_over(pass.cmd, extent);
    });
    ExecutableGraph executable(graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(device(), add_coords_comp, executable.set_layout("add_coords"));
    add = &pipeline;

    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    executable.rebind(engine, second.image(), second.view());
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    expect_coordinates_added(read_outside_the_graph(context(), first), extent, 10.0f);
    expect_coordinates_added(read_outside_the_graph(context(), second), extent, 100.0f);
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets[0], sets[1]) << "one frame in flight: one set, rewritten";
}

}  // namespace
}  // namespace xilight::gpu_tests
