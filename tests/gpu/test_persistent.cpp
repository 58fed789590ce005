// Resources that carry data from one frame to the next: a persistent image
// updated from its own previous version, a history ping-pong, and a 3D
// persistent image. Their first barriers come from the state the previous
// frame left (src tracked); the graph clears them before the first frame.
// The passes bind their resources through the descriptor sets the graph
// makes from the declared bindings.
#include "support.hpp"

#include "xilight/graph/debug.hpp"
#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <vector>

#include "test_spirv/add_coords.comp.h"
#include "test_spirv/add_coords_3d.comp.h"
#include "test_spirv/step.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{16, 8};
constexpr std::uint32_t texels = extent.width * extent.height;

TEST_F(GraphGpuTest, APersistentImageIsUpdatedFromItsOwnPreviousVersionEveryFrame) {
    gpu::Buffer host = readback_buffer(context(), texels * 4 * sizeof(float), "readback");
    Graph g;
    ImageHandle accum = g.create_persistent_image({"accum", VK_FORMAT_R32G32B32A32_SFLOAT, extent});
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    const Pipeline* add = nullptr;  // made from the layout the graph makes for the pass
    g.add_pass("accumulate", PassKind::compute, [&](PassBuilder& b) {
        accum = b.write(accum, Usage::storage_read_write_compute, {.binding = 0});
    }, [&](const PassContext& pass) {
        bind(pass.cmd, *add, pass.descriptor_set());
        dispatch_over(pass.cmd, extent);
    });
    add_copy_out(g, accum, readback, extent);

    ExecutableGraph executable(graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(device(), add_coords_comp, executable.set_layout("accumulate"));
    add = &pipeline;
    EXPECT_NE(barrier_plan_text(executable.graph(), executable.plan()).find("image 'accum' tracked -> GENERAL"),
              std::string::npos);
    for (std::uint32_t frame = 1; frame <= 4; ++frame) {
        context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        // The graph cleared it to zeros before the first frame.
        expect_coordinates_added(floats(host), extent, 0.0f, static_cast<float>(frame));
    }
}

TEST_F(GraphGpuTest, AHistoryReadsThePreviousFramesCopyWhileThisFrameWritesTheOther) {
    gpu::Buffer host = readback_buffer(context(), texels * sizeof(float), "readback");
    const auto sampler = nearest_sampler(device());
    Graph g;
    ImageHandle state = g.create_persistent_image({"state", VK_FORMAT_R32_SFLOAT, extent});
    const ImageHandle previous = g.history(state);
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    const Pipeline* step = nullptr;
    struct Copies {
        VkImage written, read;
    };
    std::vector<Copies> used;
    g.add_pass("step", PassKind::compute, [&](PassBuilder& b) {
        b.read(previous, Usage::sampled_compute, {.binding = 0, .sampler = sampler.get()});
        state = b.write(state, Usage::storage_write_compute, {.binding = 1});
    }, [&](const PassContext& pass) {
        used.push_back({pass.image(state), pass.image(previous)});
        bind(pass.cmd, *step, pass.descriptor_set());
        dispatch_over(pass.cmd, extent);
    });
    add_copy_out(g, state, readback, extent);

    ExecutableGraph executable(graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(device(), step_comp, executable.set_layout("step"));
    step = &pipeline;
    // step.comp: state = previous * 2 + 1, from zeros: 1, 3, 7, 15, 31.
    for (std::uint32_t frame = 1; frame <= 5; ++frame) {
        context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        const float want = static_cast<float>((1u << frame) - 1u);
        const std::vector<float> values = floats(host);
        std::uint32_t wrong = 0;
        for (float v : values) wrong += v == want ? 0 : 1;
        EXPECT_EQ(wrong, 0u) << "frame " << frame << ": " << values[0] << ", want " << want;
    }
    // Two physical copies swapping roles: no copy between frames.
    ASSERT_EQ(used.size(), 5u);
    EXPECT_NE(used[0].written, used[0].read);
    for (std::size_t f = 1; f < used.size(); ++f) {
        EXPECT_EQ(used[f].read, used[f - 1].written) << "frame " << f;
        EXPECT_EQ(used[f].written, used[f - 1].read) << "frame " << f;
    }
}

TEST_F(GraphGpuTest, A3DPersistentImageAccumulatesAcrossFrames) {
    constexpr std::uint32_t side = 4;
    constexpr std::uint32_t voxels = side * side * side;
    gpu::Buffer host = readback_buffer(context(), voxels * 4 * sizeof(float), "readback");
    Graph g;
    ImageHandle volume = g.create_persistent_image({.name = "volume", .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                                                    .extent = {side, side}, .type = ImageType::image_3d,
                                                    .depth = side});
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    const Pipeline* add = nullptr;
    g.add_pass("accumulate", PassKind::compute, [&](PassBuilder& b) {
        volume = b.write(volume, Usage::storage_read_write_compute, {.binding = 0});
    }, [&](const PassContext& pass) {
        bind(pass.cmd, *add, pass.descriptor_set());
        vkCmdDispatch(pass.cmd, 1, 1, 1);  // one 4x4x4 workgroup
    });
    add_copy_out(g, volume, readback, {side, side}, 1, side);

    ExecutableGraph executable(graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(device(), add_coords_3d_comp, executable.set_layout("accumulate"));
    add = &pipeline;
    for (std::uint32_t frame = 1; frame <= 3; ++frame) {
        context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        const std::vector<float> values = floats(host);
        std::uint32_t wrong = 0;
        for (std::uint32_t i = 0; i < voxels; ++i) {
            const float n = static_cast<float>(frame);
            const float want[4] = {n * static_cast<float>(i % side), n * static_cast<float>(i / side % side),
                                   n * static_cast<float>(i / (side * side)), n};
            for (int c = 0; c < 4; ++c) wrong += values[4 * i + c] == want[c] ? 0 : 1;
        }
        EXPECT_EQ(wrong, 0u) << "frame " << frame << ": the last voxel is " << values[4 * voxels - 4] << ", "
                             << values[4 * voxels - 3] << ", " << values[4 * voxels - 2];
    }
}

}  // namespace
}  // namespace xilight::gpu_tests
