// Two frames in flight: two command buffers and two fences, a host_write
// uniform buffer the host fills between record() and the submission, a
// readback import rebound to the frame's own buffer, and timings collected
// without waiting. Frame f+1 is recorded and submitted while frame f may
// still run, so nothing the two share may be written by both.
#include "support.hpp"

#include "xilight/graph/graph.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "test_spirv/uniform_to_buffer.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr std::uint32_t slots = 2;
constexpr std::uint32_t count = 64;  // vec4 values per frame: one workgroup of uniform_to_buffer.comp
constexpr VkDeviceSize bytes = count * 4 * sizeof(float);

// One command buffer and one fence per frame in flight.
class FrameSlots {
public:
    explicit FrameSlots(const gpu::Context& context) : device_(context.device()), queue_(context.queue()) {
        const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                           .queueFamilyIndex = context.queue_family()};
        VkCommandPool handle = VK_NULL_HANDLE;
        gpu::check(vkCreateCommandPool(device_, &pool, nullptr, &handle), "creating a command pool");
        pool_ = {device_, handle};
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = handle,
                                                .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = slots};
        gpu::check(vkAllocateCommandBuffers(device_, &alloc, cmds_.data()), "allocating command buffers");
        for (auto& fence : fences_) {
            const VkFenceCreateInfo info{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO,
                                         .flags = VK_FENCE_CREATE_SIGNALED_BIT};
            VkFence f = VK_NULL_HANDLE;
            gpu::check(vkCreateFence(device_, &info, nullptr, &f), "creating a fence");
            fence = {device_, f};
        }
    }
    // Waits until the frame last submitted in `slot` has finished.
    void wait(std::uint32_t slot) {
        const VkFence fence = fences_[slot].get();
        gpu::check(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), "waiting for a frame");
    }
    VkCommandBuffer begin(std::uint32_t slot) {
        const VkFence fence = fences_[slot].get();
        gpu::check(vkResetFences(device_, 1, &fence), "resetting a fence");
        gpu::check(vkResetCommandBuffer(cmds_[slot], 0), "resetting a command buffer");
        const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                             .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        gpu::check(vkBeginCommandBuffer(cmds_[slot], &begin), "beginning a frame");
        return cmds_[slot];
    }
    void submit(std::uint32_t slot) {
        gpu::check(vkEndCommandBuffer(cmds_[slot]), "ending a frame");
        const VkCommandBufferSubmitInfo cmd{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                            .commandBuffer = cmds_[slot]};
        const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                                   .commandBufferInfoCount = 1,
                                   .pCommandBufferInfos = &cmd};
        gpu::check(vkQueueSubmit2(queue_, 1, &submit, fences_[slot].get()), "submitting a frame");
    }
    ~FrameSlots() {
        for (std::uint32_t s = 0; s < slots; ++s) wait(s);
    }

private:
    VkDevice device_;
    VkQueue queue_;
    Owned<VkCommandPool, vkDestroyCommandPool> pool_;
    std::array<VkCommandBuffer, slots> cmds_{};
    std::array<Owned<VkFence, vkDestroyFence>, slots> fences_;
};

std::array<float, 4> uniform_of(std::uint32_t frame) {
    const float f = static_cast<float>(frame);
    return {f, 2.0f * f, 3.0f * f, 0.0f};
}

void expect_frame(const gpu::Buffer& host, std::uint32_t frame) {
    const std::vector<float> values = floats(host);
    const auto u = uniform_of(frame);
    std::uint32_t wrong = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        wrong += values[4 * i] == u[0] && values[4 * i + 1] == u[1] && values[4 * i + 2] == u[2] &&
                         values[4 * i + 3] == static_cast<float>(i)
                     ? 0
                     : 1;
    }
    EXPECT_EQ(wrong, 0u) << "frame " << frame << ": value 0 is " << values[0] << ", want " << u[0];
}

TEST_F(GraphGpuTest, TwoFramesInFlightEachWithItsOwnHostWrittenUniformsAndTimings) {
    std::vector<gpu::Buffer> hosts;
    for (std::uint32_t s = 0; s < slots; ++s) hosts.push_back(readback_buffer(context(), bytes, "readback"));
    const Pipeline* expand = nullptr;
    Graph g;
    BufferHandle uniforms = g.create_buffer({.name = "frame_uniforms", .size = 16, .host = HostAccess::write});
    BufferHandle values = g.create_buffer({"values", bytes});
    BufferHandle readback = import_readback(g, hosts[0], "readback", state_after(Usage::host_read));
    g.add_pass("expand", PassKind::compute, [&](PassBuilder& b) {
        b.read(uniforms, Usage::uniform_read_compute, {.binding = 0});
        values = b.write(values, Usage::storage_write_compute, {.binding = 1});
    }, [&](const PassContext& pass) {
        bind(pass.cmd, *expand, pass.descriptor_set());
        vkCmdDispatch(pass.cmd, 1, 1, 1);
    });
    add_copy_out(g, values, readback, bytes);

    ExecutableGraph executable(graph_device(), std::move(g), {.frames_in_flight = slots, .timestamps = true});
    const Pipeline pipeline = compute_pipeline(device(), uniform_to_buffer_comp, executable.set_layout("expand"));
    expand = &pipeline;
    EXPECT_NE(executable.buffer(values, 0), executable.buffer(values, 1)) << "a transient exists once per frame in flight";

    FrameSlots frames(context());
    std::vector<void*> uniform_copies;
    constexpr std::uint32_t frame_count = 8;
    for (std::uint32_t f = 0; f < frame_count; ++f) {
        const std::uint32_t slot = executable.next_slot();
        ASSERT_EQ(slot, f % slots);
        frames.wait(slot);  // frame f - 2 has finished: its set may be reused
        if (f >= slots) expect_frame(hosts[slot], f - slots);
        executable.rebind(readback, hosts[slot].handle());
        executable.record(frames.begin(slot));
        // Timings come from the frame that last used this set, read without waiting.
        if (f < slots) {
            EXPECT_FALSE(executable.latest_timings().has_value()) << "frame " << f;
        } else {
            ASSERT_TRUE(executable.latest_timings().has_value()) << "frame " << f;
            const FrameTimings t = *executable.latest_timings();  // a copy: it returns by value
            EXPECT_EQ(t.frame, f - slots);
            ASSERT_EQ(t.passes.size(), 2u);
            EXPECT_EQ(t.passes[0].pass, "expand");
            EXPECT_EQ(t.passes[1].pass, "copy_out");
            EXPECT_GE(t.passes[0].milliseconds, 0.0);
        }
        // Filled after record() and before the submission: this frame's copy.
        void* mapped = executable.host_memory(uniforms);
        if (uniform_copies.size() < slots) uniform_copies.push_back(mapped);
        EXPECT_EQ(mapped, uniform_copies[slot]);
        const auto u = uniform_of(f);
        std::memcpy(mapped, u.data(), sizeof(u));
        frames.submit(slot);
    }
    EXPECT_NE(uniform_copies[0], uniform_copies[1]);
    for (std::uint32_t f = frame_count - slots; f < frame_count; ++f) {
        frames.wait(f % slots);
        expect_frame(hosts[f % slots], f);
    }
    // The blocking form: the last recorded frame, which has finished now.
    const std::vector<PassTiming> last = executable.timings();
    ASSERT_EQ(last.size(), 2u);
    EXPECT_EQ(last[1].pass, "copy_out");
}

TEST_F(GraphGpuTest, WithoutTimestampsThereAreNoTimings) {
    Graph g;
    BufferHandle data = g.create_buffer({"data", 256});
    g.add_pass("fill", PassKind::transfer, [&](PassBuilder& b) {
        data = b.write(data, Usage::transfer_dst);
        b.set_side_effects();
    }, [&](const PassContext& pass) { vkCmdFillBuffer(pass.cmd, pass.buffer(data), 0, VK_WHOLE_SIZE, 7); });
    ExecutableGraph executable(graph_device(), std::move(g), {.frames_in_flight = 2, .timestamps = false});
    for (int i = 0; i < 3; ++i) context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    EXPECT_TRUE(executable.timings().empty());
    EXPECT_FALSE(executable.latest_timings().has_value());
}

}  // namespace
}  // namespace xilight::gpu_tests
