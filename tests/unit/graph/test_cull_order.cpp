// Culling (with the reason given) and ordering.
#include "frame.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;
using testing::pass_names;

TEST(Cull, TheFrameKeepsEveryPassInDeclarationOrder) {
    auto f = testing::shadow_shaped_graph();
    const CompiledPlan plan = compile(f.graph, testing::fake_device());
    EXPECT_TRUE(plan.culled.empty());
    EXPECT_EQ(pass_names(f.graph, plan),
              (std::vector<std::string>{"shadow_front_culled", "shadow_back_culled", "combine", "forward", "copy_out"}));
}

TEST(Cull, APassWhoseResultsNobodyReadsIsCulledWithItsReason) {
    auto f = testing::shadow_shaped_graph();
    ImageHandle debug = f.graph.create_image({"debug_view", VK_FORMAT_R8G8B8A8_UNORM, {800, 800}});
    f.graph.add_pass("debug_overlay", PassKind::graphics, [&](PassBuilder& b) {
        b.read(f.shadow, Usage::sampled_fragment);
        debug = b.color_attachment(debug);
    }, nothing);
    const CompiledPlan plan = compile(f.graph, testing::fake_device());
    ASSERT_EQ(plan.culled.size(), 1u);
    EXPECT_EQ(f.graph.passes()[plan.culled[0].pass].name, "debug_overlay");
    EXPECT_EQ(plan.culled[0].reason,
              "no kept pass reads what it writes (image 'debug_view' v1), none of it is the final contents of an "
              "imported, exported or persistent resource, and it is not marked as having side effects");
    EXPECT_FALSE(plan.resources[debug.index].used);
}

TEST(Cull, CullingPropagatesUpTheChain) {
    Graph g;
    ImageHandle a = g.create_image({"a", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle b = g.create_image({"b", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("make_a", PassKind::compute, [&](PassBuilder& pb) { a = pb.write(a, Usage::storage_write_compute); }, nothing);
    g.add_pass("a_to_b", PassKind::compute, [&](PassBuilder& pb) {
        pb.read(a, Usage::sampled_compute);
        b = pb.write(b, Usage::storage_write_compute);
    }, nothing);
    std::vector<CulledPass> culled;
    EXPECT_EQ(cull(g, culled), (std::vector<bool>{false, false}));
    EXPECT_EQ(culled.size(), 2u);
    // A frame that would record nothing is a mistake, not an empty frame.
    try {
        compile(g, testing::fake_device());
        FAIL() << "compile() accepted a graph whose passes are all culled";
    } catch (const GraphError& e) {
        ASSERT_EQ(e.problems().size(), 3u);
        EXPECT_EQ(e.problems()[0], "every pass is culled, so nothing would be recorded: mark a pass with "
                                   "set_side_effects(), or import or export what it writes");
        EXPECT_NE(e.problems()[1].find("culled 'make_a': "), std::string::npos);
        EXPECT_NE(e.problems()[2].find("culled 'a_to_b': "), std::string::npos);
    }
}

TEST(Cull, AGraphWithoutPassesOrWithoutAMemoryOracleIsAnError) {
    Graph g;
    EXPECT_THROW(compile(g, testing::fake_device()), GraphError);
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) { out = b.color_attachment(out); }, nothing);
    try {
        compile(g, CompileOptions{});
        FAIL() << "compile() accepted options without a memory oracle";
    } catch (const GraphError& e) {
        EXPECT_NE(std::string(e.what()).find("CompileOptions::memory is not set"), std::string::npos);
    }
}

TEST(Cull, SideEffectsAndExportsKeepPasses) {
    Graph g;
    ImageHandle a = g.create_image({"a", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle b = g.create_image({"b", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("make_a", PassKind::compute, [&](PassBuilder& pb) { a = pb.write(a, Usage::storage_write_compute); }, nothing);
    g.add_pass("a_to_b", PassKind::compute, [&](PassBuilder& pb) {
        pb.read(a, Usage::sampled_compute);
        b = pb.write(b, Usage::storage_write_compute);
    }, nothing);
    g.add_pass("log", PassKind::transfer, [&](PassBuilder& pb) { pb.set_side_effects(); }, nothing);
    g.export_image(b, Usage::sampled_fragment);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_TRUE(plan.culled.empty());
    EXPECT_EQ(pass_names(g, plan), (std::vector<std::string>{"make_a", "a_to_b", "log"}));
}

TEST(Cull, AClearingWriteDoesNotNeedTheWriterBeforeIt) {
    Graph g;
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("first_draw", PassKind::graphics, [&](PassBuilder& b) { out = b.color_attachment(out); }, nothing);
    g.add_pass("second_draw", PassKind::graphics, [&](PassBuilder& b) { out = b.color_attachment(out); }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(pass_names(g, plan), (std::vector<std::string>{"second_draw"}));
    ASSERT_EQ(plan.culled.size(), 1u);
    EXPECT_EQ(g.passes()[plan.culled[0].pass].name, "first_draw");
}

TEST(Order, IndependentPassesKeepTheirDeclarationOrder) {
    Graph g;
    ImageHandle img = g.create_image({"img", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    g.add_pass("independent", PassKind::transfer, [&](PassBuilder& b) { b.set_side_effects(); }, nothing);
    g.add_pass("producer", PassKind::transfer, [&](PassBuilder& b) { img = b.write(img, Usage::transfer_dst); }, nothing);
    g.add_pass("also_independent", PassKind::transfer, [&](PassBuilder& b) { b.set_side_effects(); }, nothing);
    g.add_pass("consumer", PassKind::transfer, [&](PassBuilder& b) {
        b.read(img, Usage::transfer_src);
        out = b.write(out, Usage::transfer_dst);
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(pass_names(g, plan), (std::vector<std::string>{"independent", "producer", "also_independent", "consumer"}));
}

TEST(Order, AReaderDeclaredAfterTheWriterIsAStaleUseNotAReordering) {
    Graph g;
    ImageHandle img = g.import_image({.desc = {"img", VK_FORMAT_R32_SFLOAT, {8, 8}},
                                      .initial = state_after(Usage::sampled_fragment)});
    ImageHandle copy = g.import_image({.desc = {"copy", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    const ImageHandle original = img;
    g.add_pass("overwrite", PassKind::transfer, [&](PassBuilder& b) { img = b.write(img, Usage::transfer_dst); }, nothing);
    g.add_pass("save", PassKind::transfer, [&](PassBuilder& b) {
        b.read(original, Usage::transfer_src);
        copy = b.write(copy, Usage::transfer_dst);
    }, nothing);
    EXPECT_THROW(compile(g, testing::fake_device()), GraphError);
}

TEST(Order, WriteAfterReadKeepsTheReaderFirst) {
    Graph g;
    ImageHandle img = g.import_image({.desc = {"img", VK_FORMAT_R32_SFLOAT, {8, 8}},
                                      .initial = state_after(Usage::transfer_dst)});
    ImageHandle copy = g.import_image({.desc = {"copy", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    g.add_pass("save", PassKind::transfer, [&](PassBuilder& b) {
        b.read(img, Usage::transfer_src);
        copy = b.write(copy, Usage::transfer_dst);
    }, nothing);
    g.add_pass("overwrite", PassKind::transfer, [&](PassBuilder& b) { img = b.write(img, Usage::transfer_dst); }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(pass_names(g, plan), (std::vector<std::string>{"save", "overwrite"}));
}

}  // namespace
}  // namespace xilight::graph
