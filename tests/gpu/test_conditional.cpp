// Conditional passes (PassBuilder::set_conditional, ExecutableGraph::set_enabled)
// on the device, under validation and synchronization validation: a pass
// switched off records nothing but its barriers, so the persistent image it
// writes keeps its contents, and switching it back needs no recompilation.
#include "support.hpp"

#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <vector>

#include "test_spirv/add_coords.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{16, 8};
constexpr std::uint32_t texels = extent.width * extent.height;

// "accumulate" adds (x, y, 0, 1) to a persistent image every execution it is
// on; "restart", a graphics pass that clears the image to zero before it, is
// on only when asked. The image then counts the executions since the last restart.
TEST_F(GraphGpuTest, ASwitchedOffPassLeavesThePersistentImageItWritesAsItWas) {
    gpu::Buffer host = readback_buffer(context(), texels * 4 * sizeof(float), "readback");
    Graph g;
    ImageHandle accum = g.create_persistent_image({"accum", VK_FORMAT_R32G32B32A32_SFLOAT, extent});
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    const PassHandle restart = g.add_pass("restart", PassKind::graphics, [&](PassBuilder& b) {
        b.set_conditional();
        accum = b.color_attachment(accum, AttachmentOps::clear_color(0, 0, 0, 0));
    }, [](const PassContext&) {});  // the clear is all it does
    const Pipeline* add = nullptr;
    const PassHandle accumulate = g.add_pass("accumulate", PassKind::compute, [&](PassBuilder& b) {
        b.set_conditional();
        accum = b.write(accum, Usage::storage_read_write_compute, {.binding = 0});
    }, [&](const PassContext& pass) {
        bind(pass.cmd, *add, pass.descriptor_set());
        dispatch_over(pass.cmd, extent);
    });
    add_copy_out(g, accum, readback, extent);

    ExecutableGraph executable(graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(device(), add_coords_comp, executable.set_layout(accumulate));
    add = &pipeline;
    const VkDescriptorSetLayout layout = executable.set_layout(accumulate);
    struct Step {
        bool restart, accumulate;
        float count;  // executions accumulated since the last restart
    };
    const std::vector<Step> steps{{false, true, 1}, {false, true, 2}, {false, false, 2}, {false, false, 2},
                                  {true, true, 1},  {false, true, 2}, {true, false, 0}, {false, true, 1}};
    for (std::size_t i = 0; i < steps.size(); ++i) {
        SCOPED_TRACE("execution " + std::to_string(i + 1));
        executable.set_enabled(restart, steps[i].restart);
        executable.set_enabled(accumulate, steps[i].accumulate);
        EXPECT_EQ(executable.enabled(restart), steps[i].restart);
        context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        expect_coordinates_added(floats(host), extent, 0.0f, steps[i].count);
    }
    // The same executable graph all along: its layouts are the ones the pipeline was made with.
    EXPECT_EQ(executable.set_layout(accumulate), layout);
    EXPECT_EQ(context().validation_messages(), 0u);
}

TEST_F(GraphGpuTest, OnlyAConditionalPassOfTheGraphCanBeSwitched) {
    gpu::Buffer host = readback_buffer(context(), texels * 4 * sizeof(float), "readback");
    Graph g;
    ImageHandle image = g.create_image({"image", VK_FORMAT_R32G32B32A32_SFLOAT, extent});
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    const PassHandle clear = g.add_pass("clear", PassKind::graphics, [&](PassBuilder& b) {
        image = b.color_attachment(image, AttachmentOps::clear_color(1, 2, 3, 4));
    }, [](const PassContext&) {});
    add_copy_out(g, image, readback, extent);
    ExecutableGraph executable(graph_device(), std::move(g));
    try {
        executable.set_enabled(clear, false);
        ADD_FAILURE() << "an unconditional pass was switched off";
    } catch (const GraphError& e) {
        EXPECT_EQ(std::string(e.what()), "set_enabled: pass 'clear' is not conditional (PassBuilder::set_conditional)");
    }
    Graph other;
    const PassHandle foreign = other.add_pass("foreign", PassKind::compute, [](PassBuilder& b) {
        b.set_conditional();
        b.set_side_effects();
    }, [](const PassContext&) {});
    EXPECT_THROW(executable.set_enabled(foreign, false), GraphError);
    EXPECT_TRUE(executable.enabled(clear));
}

}  // namespace
}  // namespace xilight::gpu_tests
