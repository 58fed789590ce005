// A chain of transients with disjoint lifetimes, a -> b -> c -> d, each
// computed from the one before: with aliasing a/c and b/d share memory.
// The output must not depend on it, and executions must not race. The VMA
// recipe allocates for the resource of every block that holds one.
#include "support.hpp"

#include "xilight/graph/graph.hpp"
#include "xilight/graph/vma_allocator.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "test_spirv/fill.comp.h"
#include "test_spirv/step.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{64, 64};
constexpr std::uint32_t texels = extent.width * extent.height;
constexpr VkDeviceSize bytes = texels * sizeof(float);

// fill: a = x + y * width; three steps of v * 2 + 1: d = 8a + 7.
float expected(std::uint32_t i) { return 8.0f * static_cast<float>(i) + 7.0f; }

// The pipelines and descriptor sets outlive the graph that records with them.
struct ChainPipelines {
    explicit ChainPipelines(VkDevice device)
        : fill(compute_pipeline(device, fill_comp, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE})),
          step(compute_pipeline(device, step_comp,
                                {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE})),
          descriptors(device) {
        fill_set = descriptors.allocate(fill);
        for (VkDescriptorSet& set : step_sets) set = descriptors.allocate(step);
    }
    Pipeline fill;
    Pipeline step;
    Descriptors descriptors;
    VkDescriptorSet fill_set = VK_NULL_HANDLE;
    std::array<VkDescriptorSet, 3> step_sets{};
};

struct Chain {
    std::unique_ptr<ExecutableGraph> executable;
    std::array<ImageHandle, 4> images;  // a, b, c, d
};

// The readback buffer is imported in the state the host leaves it in
// (host_read): true before every execution after the first, harmless before it.
Chain build_chain(const gpu::Context& context, ChainPipelines& p, const gpu::Buffer& host, bool alias,
                  MemoryAllocator* allocator = nullptr) {
    Graph g;
    Chain chain;
    const std::array<const char*, 4> image_names = {"a", "b", "c", "d"};
    for (std::size_t i = 0; i < image_names.size(); ++i) {
        chain.images[i] = g.create_image({image_names[i], VK_FORMAT_R32_SFLOAT, extent});
    }
    ImageHandle& a = chain.images[0];
    ImageHandle& d = chain.images[3];
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    g.add_pass("fill_a", PassKind::compute, [&](PassBuilder& builder) {
        a = builder.write(a, Usage::storage_write_compute);
    }, [&p](const PassContext& pass) {
        bind(pass.cmd, p.fill, p.fill_set);
        dispatch_over(pass.cmd, extent);
    });
    const std::array<const char*, 3> names = {"a_to_b", "b_to_c", "c_to_d"};
    for (std::size_t i = 0; i < names.size(); ++i) {
        ImageHandle& source = chain.images[i];
        ImageHandle& target = chain.images[i + 1];
        g.add_pass(names[i], PassKind::compute, [&](PassBuilder& builder) {
            builder.read(source, Usage::sampled_compute);
            target = builder.write(target, Usage::storage_write_compute);
        }, [&p, i](const PassContext& pass) {
            bind(pass.cmd, p.step, p.step_sets[i]);
            dispatch_over(pass.cmd, extent);
        });
    }
    g.add_pass("copy_out", PassKind::transfer, [&](PassBuilder& builder) {
        builder.read(d, Usage::transfer_src);
        readback = builder.write(readback, Usage::transfer_dst);
    }, [d, readback](const PassContext& pass) {
        copy_image_to_buffer(pass.cmd, pass.image(d), extent, pass.buffer(readback));
    });

    DeviceContext device = context.graph_device();
    device.allocator = allocator;
    chain.executable = std::make_unique<ExecutableGraph>(device, std::move(g), ExecutableOptions{.alias_memory = alias});
    const ExecutableGraph& e = *chain.executable;
    p.descriptors.storage_image(p.fill_set, 0, e.view(a));
    for (std::size_t i = 0; i < 3; ++i) {
        p.descriptors.sampled(p.step_sets[i], 0, e.view(chain.images[i]));
        p.descriptors.storage_image(p.step_sets[i], 1, e.view(chain.images[i + 1]));
    }
    return chain;
}

void expect_chain_result(const gpu::Buffer& host, const std::string& what) {
    const std::vector<float> values = floats(host);
    std::uint32_t wrong = 0;
    for (std::uint32_t i = 0; i < texels; ++i) wrong += values[i] == expected(i) ? 0 : 1;
    EXPECT_EQ(wrong, 0u) << what << ": first texels " << values[0] << ", " << values[1] << " (want "
                         << expected(0) << ", " << expected(1) << ")";
}

TEST_F(GraphGpuTest, AliasingSavesMemoryAndGivesTheSameResult) {
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    ChainPipelines pipelines(device());

    VkDeviceSize separate_bytes = 0;
    {
        Chain separate = build_chain(context(), pipelines, host, false);
        EXPECT_EQ(separate.executable->plan().blocks.size(), 4u);
        separate_bytes = separate.executable->device_memory_bytes();
        context().submit_and_wait([&](VkCommandBuffer cmd) { separate.executable->record(cmd); });
        expect_chain_result(host, "without aliasing");
    }

    std::fill_n(static_cast<float*>(host.mapped()), texels, -1.0f);
    Chain aliased = build_chain(context(), pipelines, host, true);
    const CompiledPlan& plan = aliased.executable->plan();
    ASSERT_EQ(plan.blocks.size(), 2u);
    EXPECT_EQ(plan.resources[aliased.images[0].index].block, plan.resources[aliased.images[2].index].block);
    EXPECT_EQ(plan.resources[aliased.images[1].index].block, plan.resources[aliased.images[3].index].block);
    const VkDeviceSize aliased_bytes = aliased.executable->device_memory_bytes();
    std::cout << "transient device memory: " << separate_bytes << " bytes without aliasing, " << aliased_bytes
              << " bytes with aliasing\n";
    EXPECT_LT(aliased_bytes, separate_bytes);
    context().submit_and_wait([&](VkCommandBuffer cmd) { aliased.executable->record(cmd); });
    expect_chain_result(host, "with aliasing");
}

// Two executions in one command buffer let synchronization validation see
// the hand-over between them: 'a' reuses the memory the previous execution's
// 'c' was read from. Then one recording submitted three times.
TEST_F(GraphGpuTest, AliasedGraphExecutesManyTimesWithoutHazards) {
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    ChainPipelines pipelines(device());
    Chain aliased = build_chain(context(), pipelines, host, true);
    ASSERT_EQ(aliased.executable->plan().blocks.size(), 2u);

    context().submit_and_wait([&](VkCommandBuffer cmd) {
        aliased.executable->record(cmd);
        aliased.executable->record(cmd);
    });
    expect_chain_result(host, "two executions in one command buffer");

    ReusableCommands commands(context());
    commands.record([&](VkCommandBuffer cmd) { aliased.executable->record(cmd); });
    for (int submission = 1; submission <= 3; ++submission) {
        std::fill_n(static_cast<float*>(host.mapped()), texels, -1.0f);
        commands.submit_and_wait();
        expect_chain_result(host, "submission " + std::to_string(submission));
    }
}

// xilight/graph/vma_allocator.hpp over a stand-in of VMA (vma_stand_in/),
// whose AUTO usages need the image or buffer, as VMA's do.
struct StandInVma {
    explicit StandInVma(const gpu::Context& context) : state{context.physical_device(), context.device()} {}
    VmaAllocator_T state;
    VmaGraphAllocator allocator{&state};
};

TEST_F(GraphGpuTest, TheVmaRecipeAllocatesForTheResourceOfEveryBlockThatHoldsOne) {
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    ChainPipelines pipelines(device());
    {
        StandInVma vma(context());
        Chain separate = build_chain(context(), pipelines, host, false, &vma.allocator);
        EXPECT_EQ(vma.state.for_images, 4) << "each image's memory asked for by the image";
        EXPECT_EQ(vma.state.by_requirements, 0);
        context().submit_and_wait([&](VkCommandBuffer cmd) { separate.executable->record(cmd); });
        expect_chain_result(host, "without aliasing");
        separate.executable.reset();
        EXPECT_EQ(vma.state.live, 0) << "every allocation freed";
    }
    std::fill_n(static_cast<float*>(host.mapped()), texels, -1.0f);
    StandInVma shared(context());
    Chain aliased = build_chain(context(), pipelines, host, true, &shared.allocator);
    EXPECT_EQ(shared.state.for_images, 0);
    EXPECT_EQ(shared.state.by_requirements, 2) << "a/c and b/d, by their union's requirements";
    context().submit_and_wait([&](VkCommandBuffer cmd) { aliased.executable->record(cmd); });
    expect_chain_result(host, "with aliasing");

    // Buffers: a host-written one (mapped) and a device-local one, copied out.
    Graph g;
    BufferHandle uniforms = g.create_buffer({.name = "uniforms", .size = bytes, .host = HostAccess::write});
    BufferHandle values = g.create_buffer({"values", bytes});
    BufferHandle readback = import_readback(g, host, "readback", state_after(Usage::host_read));
    g.add_pass("upload", PassKind::transfer, [&](PassBuilder& b) {
        b.read(uniforms, Usage::transfer_src);
        values = b.write(values, Usage::transfer_dst);
    }, [uniforms, values](const PassContext& pass) {
        const VkBufferCopy all{0, 0, bytes};
        vkCmdCopyBuffer(pass.cmd, pass.buffer(uniforms), pass.buffer(values), 1, &all);
    });
    add_copy_out(g, values, readback, bytes);
    StandInVma vma(context());
    DeviceContext with_vma = graph_device();
    with_vma.allocator = &vma.allocator;
    ExecutableGraph buffers(with_vma, std::move(g));
    EXPECT_EQ(vma.state.for_buffers, 2);
    EXPECT_EQ(vma.state.for_images + vma.state.by_requirements, 0);
    auto* written = static_cast<float*>(buffers.host_memory(uniforms));
    ASSERT_NE(written, nullptr) << "the host-written buffer is mapped";
    for (std::uint32_t i = 0; i < texels; ++i) written[i] = expected(i);
    context().submit_and_wait([&](VkCommandBuffer cmd) { buffers.record(cmd); });
    expect_chain_result(host, "through the buffers");
}

}  // namespace
}  // namespace xilight::gpu_tests
