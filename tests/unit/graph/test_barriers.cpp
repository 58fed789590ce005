// The exact barrier plan, compared as text.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

TEST(Barriers, ShadowCombineForwardIntoAnImportedImage) {
    auto f = testing::shadow_shaped_graph();
    const CompiledPlan plan = compile(f.graph, testing::fake_device(true));
    // First uses discard (UNDEFINED) but wait for the memory's previous user:
    // an aliased block's previous occupant, or the previous execution.
    const std::string expected =
        "pass 'shadow_front_culled' (graphics)\n"
        "  image 'shadow_back_faces' UNDEFINED -> ATTACHMENT_OPTIMAL | src ALL_TRANSFER NONE"
        " | dst EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_READ|DEPTH_STENCIL_ATTACHMENT_WRITE\n"
        "pass 'shadow_back_culled' (graphics)\n"
        "  image 'shadow_front_faces' UNDEFINED -> ATTACHMENT_OPTIMAL"
        " | src EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_WRITE"
        " | dst EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_READ|DEPTH_STENCIL_ATTACHMENT_WRITE\n"
        "pass 'combine' (compute)\n"
        "  image 'shadow_back_faces' ATTACHMENT_OPTIMAL -> READ_ONLY_OPTIMAL"
        " | src EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_WRITE"
        " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
        "  image 'shadow_front_faces' ATTACHMENT_OPTIMAL -> READ_ONLY_OPTIMAL"
        " | src EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_WRITE"
        " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
        "  image 'shadow_depth' UNDEFINED -> GENERAL | src FRAGMENT_SHADER NONE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
        "pass 'forward' (graphics)\n"
        "  image 'shadow_depth' GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
        " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
        "  image 'radiance' UNDEFINED -> ATTACHMENT_OPTIMAL | src COMPUTE_SHADER NONE"
        " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
        "  image 'camera_depth' UNDEFINED -> ATTACHMENT_OPTIMAL | src COMPUTE_SHADER NONE"
        " | dst EARLY_FRAGMENT_TESTS|LATE_FRAGMENT_TESTS DEPTH_STENCIL_ATTACHMENT_READ|DEPTH_STENCIL_ATTACHMENT_WRITE\n"
        "pass 'copy_out' (transfer)\n"
        "  image 'radiance' ATTACHMENT_OPTIMAL -> TRANSFER_SRC_OPTIMAL | src COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE"
        " | dst ALL_TRANSFER TRANSFER_READ\n"
        "  image 'target' UNDEFINED -> TRANSFER_DST_OPTIMAL | src NONE NONE | dst ALL_TRANSFER TRANSFER_WRITE\n"
        "after the graph\n"
        "  image 'target' TRANSFER_DST_OPTIMAL -> TRANSFER_SRC_OPTIMAL | src ALL_TRANSFER TRANSFER_WRITE"
        " | dst ALL_TRANSFER TRANSFER_READ\n";
    EXPECT_EQ(barrier_plan_text(f.graph, plan), expected);
}

TEST(Barriers, ReadAfterReadNeedsNone) {
    Graph g;
    ImageHandle tex = g.import_image({.desc = {"texture", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}},
                                      .initial = state_after(Usage::transfer_dst)});
    ImageHandle out1 = g.import_image({.desc = {"out1", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}},
                                       .initial = state_after(Usage::color_attachment)});
    ImageHandle out2 = g.import_image({.desc = {"out2", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}},
                                       .initial = state_after(Usage::color_attachment)});
    for (auto* out : {&out1, &out2}) {
        const std::string name = out == &out1 ? "first" : "second";
        g.add_pass(name, PassKind::graphics, [&](PassBuilder& b) {
            b.read(tex, Usage::sampled_fragment);
            *out = b.color_attachment(*out, AttachmentOps::keep());
        }, nothing);
    }
    const CompiledPlan plan = compile(g, testing::fake_device());
    ASSERT_EQ(plan.passes.size(), 2u);
    ASSERT_EQ(plan.passes[1].before.images.size(), 1u);  // only out2's write-after-write
    EXPECT_EQ(plan.passes[1].before.images[0].resource, out2.index);
    EXPECT_TRUE(plan.final_barriers.empty());
}

TEST(Barriers, AnImportAlreadyInTheRightStateNeedsNone) {
    Graph g;
    ImageHandle tex = g.import_image({.desc = {"texture", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}},
                                      .initial = state_after(Usage::sampled_fragment),
                                      .final = state_after(Usage::sampled_fragment)});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}},
                                      .initial = {},
                                      .final = state_after(Usage::present)});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        b.read(tex, Usage::sampled_fragment);
        out = b.color_attachment(out);
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'draw' (graphics)\n"
              "  image 'out' UNDEFINED -> ATTACHMENT_OPTIMAL | src NONE NONE"
              " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "after the graph\n"
              "  image 'out' ATTACHMENT_OPTIMAL -> PRESENT_SRC | src COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE"
              " | dst NONE NONE\n");
}

TEST(Barriers, BuffersGetExecutionAndMemoryDependencies) {
    Graph g;
    BufferHandle data = g.create_buffer({"data", 1024});
    BufferHandle readback = g.import_buffer({.desc = {"readback", 1024}, .final = state_after(Usage::host_read)});
    g.add_pass("produce", PassKind::compute, [&](PassBuilder& b) { data = b.write(data, Usage::storage_write_compute); }, nothing);
    g.add_pass("consume", PassKind::compute, [&](PassBuilder& b) {
        b.read(data, Usage::storage_read_compute);
        b.set_side_effects();
    }, nothing);
    g.add_pass("copy", PassKind::transfer, [&](PassBuilder& b) {
        b.read(data, Usage::transfer_src);
        readback = b.write(readback, Usage::transfer_dst);
    }, nothing);
    g.add_pass("rewrite", PassKind::compute, [&](PassBuilder& b) {
        data = b.write(data, Usage::storage_write_compute);
        b.set_side_effects();
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              // The previous execution's 'rewrite' wrote it last.
              "pass 'produce' (compute)\n"
              "  buffer 'data' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "pass 'consume' (compute)\n"
              "  buffer 'data' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_READ\n"
              "pass 'copy' (transfer)\n"
              "  buffer 'data' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst ALL_TRANSFER TRANSFER_READ\n"
              "pass 'rewrite' (compute)\n"
              "  buffer 'data' | src COMPUTE_SHADER|ALL_TRANSFER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "after the graph\n"
              "  buffer 'readback' | src ALL_TRANSFER TRANSFER_WRITE | dst HOST HOST_READ\n");
}

}  // namespace
}  // namespace xilight::graph
