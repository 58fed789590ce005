// An engine-owned image imported by two graphs with one TrackedState: each
// graph's first barrier starts from the state the other left, so the engine
// writes no hand-over barrier and restores no `initial` state.
#include "support.hpp"

#include "xilight/graph/debug.hpp"
#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <memory>

#include "test_spirv/add_coords.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{16, 16};
constexpr VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkDeviceSize bytes = extent.width * extent.height * 4 * sizeof(float);

ImportedImage tracked_import(const Image& image, TrackedState& state) {
    // Filled member by member: GCC 12 warns falsely about the std::string of
    // a designated-initializer temporary.
    ImportedImage import;
    import.desc = {"probe", format, extent};
    import.image = image.image();
    import.view = image.view();
    import.tracked = &state;
    return import;
}

TEST_F(GraphGpuTest, ATrackedImportIsHandedFromOneGraphToTheOtherWithoutTheEngine) {
    const Image engine(context(), format, extent,
                       VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    clear_outside_the_graph(context(), engine, 10.0f);
    // The engine says once what it did; from then on the graphs keep it.
    TrackedState state{{state_after(Usage::transfer_dst)}};

    // Graph 'update' adds the coordinates; graph 'readout' copies to the host.
    const Pipeline* add = nullptr;
    Graph update;
    ImageHandle in_update = update.import_image(tracked_import(engine, state));
    update.add_pass("add_coords", PassKind::compute, [&](PassBuilder& b) {
        in_update = b.write(in_update, Usage::storage_read_write_compute, {.binding = 0});
    }, [&](const PassContext& pass) {
        bind(pass.cmd, *add, pass.descriptor_set());
        dispatch_over(pass.cmd, extent);
    });
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    Graph readout;
    ImageHandle in_readout = readout.import_image(tracked_import(engine, state));
    BufferHandle readback = import_readback(readout, host, "readback", state_after(Usage::host_read));
    add_copy_out(readout, in_readout, readback, extent);
    ExecutableGraph updater(graph_device(), std::move(update));
    ExecutableGraph reader(graph_device(), std::move(readout));
    const Pipeline pipeline = compute_pipeline(device(), add_coords_comp, updater.set_layout("add_coords"));
    add = &pipeline;
    EXPECT_NE(barrier_plan_text(reader.graph(), reader.plan())
                  .find("image 'probe' tracked -> TRANSFER_SRC_OPTIMAL | src tracked | dst ALL_TRANSFER TRANSFER_READ"),
              std::string::npos);

    // Both graphs in one command buffer: the hand-over is inside it.
    context().submit_and_wait([&](VkCommandBuffer cmd) {
        updater.record(cmd);
        reader.record(cmd);
    });
    expect_coordinates_added(floats(host), extent, 10.0f, 1.0f);
    // Reads leave no access to make visible, only stages to wait for.
    EXPECT_EQ(state.subresources,
              (std::vector<ResourceState>{
                  {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}}));
    // Separate submissions, and the reader twice in a row (a read after a read).
    context().submit_and_wait([&](VkCommandBuffer cmd) { updater.record(cmd); });
    context().submit_and_wait([&](VkCommandBuffer cmd) { reader.record(cmd); });
    context().submit_and_wait([&](VkCommandBuffer cmd) { reader.record(cmd); });
    expect_coordinates_added(floats(host), extent, 10.0f, 2.0f);
    context().submit_and_wait([&](VkCommandBuffer cmd) { updater.record(cmd); });
    EXPECT_EQ(state.subresources,
              (std::vector<ResourceState>{{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_GENERAL}}));
    context().submit_and_wait([&](VkCommandBuffer cmd) { reader.record(cmd); });
    expect_coordinates_added(floats(host), extent, 10.0f, 3.0f);
}

}  // namespace
}  // namespace xilight::gpu_tests
