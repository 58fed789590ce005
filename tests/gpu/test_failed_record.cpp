// A first record() that throws, by a pass callback's own exception or by the
// access check refusing a handle, leaves the graph as it was: the engine
// throws that command buffer away, so the clears of the persistent copies in
// it never ran. The frames recorded after it start from zeros and are clean
// under synchronization validation (the fixture's TearDown checks).
#include "support.hpp"

#include "xilight/graph/graph.hpp"
#include "xilight/graph/plan.hpp"

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "test_spirv/step.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{16, 8};
constexpr std::uint32_t texels = extent.width * extent.height;

// A persistent image updated from its own history (step.comp: state =
// previous * 2 + 1), whose pass misbehaves the first time it records.
void run_after_a_failed_first_frame(gpu::Context& context,
                                    const std::function<void(const PassContext&, ImageHandle state)>& misbehave) {
    gpu::Buffer host = readback_buffer(context, texels * sizeof(float), "readback");
    const auto sampler = nearest_sampler(context.device());
    Graph g;
    ImageHandle state = g.create_persistent_image({"state", VK_FORMAT_R32_SFLOAT, extent});
    const ImageHandle previous = g.history(state);
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    const Pipeline* step = nullptr;
    bool first = true;
    g.add_pass("step", PassKind::compute, [&](PassBuilder& b) {
        b.read(previous, Usage::sampled_compute, {.binding = 0, .sampler = sampler.get()});
        state = b.write(state, Usage::storage_write_compute, {.binding = 1});
    }, [&](const PassContext& pass) {
        if (std::exchange(first, false)) misbehave(pass, state);
        bind(pass.cmd, *step, pass.descriptor_set());
        dispatch_over(pass.cmd, extent);
    });
    add_copy_out(g, state, readback, extent);

    ExecutableGraph executable(context.graph_device(), std::move(g), {.checked_access = true});
    const Pipeline pipeline = compute_pipeline(context.device(), step_comp, executable.set_layout("step"));
    step = &pipeline;
    EXPECT_ANY_THROW(context.submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); }));
    EXPECT_EQ(executable.frames_recorded(), 0u) << "a failed frame is not counted";
    for (std::uint32_t frame = 1; frame <= 3; ++frame) {
        context.submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        const float want = static_cast<float>((1u << frame) - 1u);  // from zeros: 1, 3, 7
        const std::vector<float> values = floats(host);
        std::uint32_t wrong = 0;
        for (float v : values) wrong += v == want ? 0 : 1;
        EXPECT_EQ(wrong, 0u) << "frame " << frame << ": " << values[0] << ", want " << want;
    }
}

TEST_F(GraphGpuTest, AFirstFrameWhosePassThrowsLeavesThePersistentImageToBeCleared) {
    run_after_a_failed_first_frame(context(), [](const PassContext&, ImageHandle) {
        throw std::runtime_error("the engine's pass failed");
    });
}

TEST_F(GraphGpuTest, AFirstFrameTheAccessCheckRefusesLeavesThePersistentImageToBeCleared) {
    run_after_a_failed_first_frame(context(), [](const PassContext& pass, ImageHandle state) {
        const ImageHandle undeclared{state.index, 7, state.graph};  // a version the pass neither reads nor writes
        EXPECT_THROW(pass.image(undeclared), GraphError);
        pass.image(undeclared);  // refused again: the frame's recording ends here
    });
}

TEST(CheckedAccess, IsOnByDefaultWhateverTheEnginesNdebug) {
    // The library's build sets the default (XILIGHT_GRAPH_CHECKED_ACCESS, ON);
    // this test is compiled with the tests' own NDEBUG, which must not matter.
    EXPECT_TRUE(checked_access_by_default());
    EXPECT_TRUE(ExecutableOptions{}.checked_access);
}

}  // namespace
}  // namespace xilight::gpu_tests
