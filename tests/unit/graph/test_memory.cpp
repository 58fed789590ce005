// Lifetimes and memory aliasing decisions.
#include "frame.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

TEST(Lifetimes, FirstAndLastUseAndUsageFlags) {
    auto f = testing::shadow_shaped_graph();
    const CompiledPlan plan = compile(f.graph, testing::fake_device());
    const ResourcePlan& shadow = plan.resources[f.shadow.index];
    EXPECT_EQ(shadow.first_use, 2u);
    EXPECT_EQ(shadow.last_use, 3u);
    EXPECT_EQ(shadow.image_usage, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    const ResourcePlan& back = plan.resources[f.back_faces.index];
    EXPECT_EQ(back.image_usage, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    EXPECT_EQ(plan.resources[f.target.index].block, invalid_index);  // imported: not allocated
}

TEST(Aliasing, DisjointLifetimesShareBlocks) {
    auto f = testing::shadow_shaped_graph();
    const CompiledPlan plan = compile(f.graph, testing::fake_device(true));
    // radiance (passes 3-4) reuses the front-culled map's memory (0-2), the
    // camera depth (3) the back-culled map's (1-2); the combined map (2-3)
    // overlaps everything else.
    ASSERT_EQ(plan.blocks.size(), 3u);
    EXPECT_EQ(plan.resources[f.back_faces.index].block, plan.resources[f.radiance.index].block);
    EXPECT_EQ(plan.resources[f.front_faces.index].block, plan.resources[f.depth.index].block);
    EXPECT_NE(plan.resources[f.shadow.index].block, plan.resources[f.radiance.index].block);
    EXPECT_EQ(plan.blocks[plan.resources[f.radiance.index].block].size, 800u * 800u * 16u);
}

TEST(Aliasing, OffGivesEveryTransientItsOwnBlockAndMoreMemory) {
    auto aliased = testing::shadow_shaped_graph();
    auto separate = testing::shadow_shaped_graph();
    const CompiledPlan with = compile(aliased.graph, testing::fake_device(true));
    const CompiledPlan without = compile(separate.graph, testing::fake_device(false));
    EXPECT_EQ(without.blocks.size(), 5u);
    const VkDeviceSize expected_without = 3 * 1024 * 1024 * 4 + 800 * 800 * 16 + 800 * 800 * 4;
    EXPECT_EQ(without.transient_bytes(), expected_without);
    EXPECT_EQ(with.transient_bytes(), 800u * 800u * 16u + 2 * 1024u * 1024u * 4u);
    EXPECT_LT(with.transient_bytes(), without.transient_bytes());
}

// a -> b -> c, where a (passes 0-1) and c (2-3) could share memory.
Graph chain(bool export_c) {
    Graph g;
    ImageHandle a = g.create_image({"a", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle b = g.create_image({"b", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle c = g.create_image({"c", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("make_a", PassKind::compute, [&](PassBuilder& p) { a = p.write(a, Usage::storage_write_compute); }, nothing);
    g.add_pass("a_to_b", PassKind::compute, [&](PassBuilder& p) {
        p.read(a, Usage::sampled_compute);
        b = p.write(b, Usage::storage_write_compute);
    }, nothing);
    g.add_pass("b_to_c", PassKind::compute, [&](PassBuilder& p) {
        p.read(b, Usage::sampled_compute);
        c = p.write(c, Usage::storage_write_compute);
    }, nothing);
    if (export_c) {
        g.export_image(c, Usage::sampled_fragment);
    } else {
        g.add_pass("use_c", PassKind::compute, [&](PassBuilder& p) {
            p.read(c, Usage::sampled_compute);
            p.set_side_effects();
        }, nothing);
    }
    return g;
}

TEST(Aliasing, DisjointCompatibleTransientsShare) {
    const Graph g = chain(false);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(plan.blocks.size(), 2u);
    EXPECT_EQ(plan.resources[0].block, plan.resources[2].block);
}

TEST(Aliasing, ExportsNeverShare) {
    const Graph g = chain(true);
    EXPECT_EQ(compile(g, testing::fake_device()).blocks.size(), 3u);
}

TEST(Aliasing, IncompatibleMemoryTypesNeverShare) {
    const Graph g = chain(false);
    CompileOptions options{true, [](const ResourceDecl& r, VkImageUsageFlags u, VkBufferUsageFlags bu) {
        MemoryRequirements m = testing::fake_memory(r, u, bu);
        m.memory_type_bits = r.image.name == "c" ? 0x2u : 0x1u;
        return m;
    }};
    EXPECT_EQ(compile(g, options).blocks.size(), 3u);
}

}  // namespace
}  // namespace xilight::graph
