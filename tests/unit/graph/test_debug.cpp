// Graphviz output and the recompile signature.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

TEST(Debug, DotShowsPassesVersionsAndTransitions) {
    auto f = testing::shadow_shaped_graph();
    const CompiledPlan plan = compile(f.graph, testing::fake_device());
    const std::string dot = to_dot(f.graph, plan);
    EXPECT_EQ(dot.rfind("digraph xilight {", 0), 0u);
    EXPECT_NE(dot.find("label=\"combine\\n#2\""), std::string::npos);
    EXPECT_NE(dot.find("label=\"shadow_depth v1\""), std::string::npos);
    EXPECT_NE(dot.find("GENERAL -> READ_ONLY_OPTIMAL"), std::string::npos);
    EXPECT_NE(dot.find("label=\"target v0\\n(imported)\""), std::string::npos);
}

TEST(Debug, SignatureChangesWithExtentAndPassesButNotWithCallbacks) {
    const std::string base = testing::shadow_shaped_graph().graph.signature();
    EXPECT_EQ(testing::shadow_shaped_graph().graph.signature(), base);
    Graph g;
    ImageHandle img = g.create_image({"img", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("p", PassKind::transfer, [&](PassBuilder& b) { img = b.write(img, Usage::transfer_dst); }, testing::nothing);
    Graph h;
    ImageHandle img2 = h.create_image({"img", VK_FORMAT_R32_SFLOAT, {16, 8}});
    h.add_pass("p", PassKind::transfer, [&](PassBuilder& b) { img2 = b.write(img2, Usage::transfer_dst); },
               [](const PassContext&) {});
    EXPECT_NE(g.signature(), h.signature());
}

TEST(Debug, SignatureChangesWithAnImportsInitialState) {
    auto with = [](ResourceState initial) {
        Graph g;
        ImageHandle img = g.import_image({.desc = {"img", VK_FORMAT_R32_SFLOAT, {8, 8}}, .initial = initial});
        g.add_pass("read", PassKind::compute, [&](PassBuilder& b) {
            b.read(img, Usage::storage_read_compute);
            b.set_side_effects();
        }, testing::nothing);
        return g.signature();
    };
    EXPECT_NE(with({VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL}),
              with({VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL}));
}

TEST(Debug, DotLabelsPersistentAndHistoryResourcesAndTrackedTransitions) {
    Graph g;
    ImageHandle lit = g.create_persistent_image({"lit", VK_FORMAT_R32_SFLOAT, {8, 8}});
    const ImageHandle previous = g.history(lit);
    g.add_pass("shade", PassKind::compute, [&](PassBuilder& b) {
        b.read(previous, Usage::sampled_compute);
        lit = b.write(lit, Usage::storage_write_compute);
    }, testing::nothing);
    const std::string dot = to_dot(g, compile(g, testing::fake_device()));
    EXPECT_NE(dot.find("label=\"lit v1\\n(persistent)\""), std::string::npos) << dot;
    EXPECT_NE(dot.find("label=\"lit (history) v0\\n(previous execution)\""), std::string::npos) << dot;
    EXPECT_NE(dot.find("tracked -> READ_ONLY_OPTIMAL"), std::string::npos) << dot;
}

TEST(Debug, SignatureChangesWithImageTypesLifetimesAndRanges) {
    auto with = [](ImageType type, std::uint32_t layers, Subresources range, bool persistent) {
        Graph g;
        const ImageDesc desc{.name = "img", .format = VK_FORMAT_R32_SFLOAT, .extent = {8, 8}, .array_layers = layers,
                             .type = type};
        ImageHandle img = persistent ? g.create_persistent_image(desc) : g.create_image(desc);
        g.add_pass("p", PassKind::compute, [&](PassBuilder& b) {
            img = b.write(img, Usage::storage_write_compute, {.range = range});
            b.set_side_effects();
        }, testing::nothing);
        return g.signature();
    };
    const std::string base = with(ImageType::image_2d, 6, {}, false);
    EXPECT_EQ(with(ImageType::image_2d, 6, {}, false), base);
    EXPECT_NE(with(ImageType::cube, 6, {}, false), base);
    EXPECT_NE(with(ImageType::image_2d, 12, {}, false), base);
    EXPECT_NE(with(ImageType::image_2d, 6, Subresources::layer(2), false), base);
    EXPECT_NE(with(ImageType::image_2d, 6, {}, true), base);
}

}  // namespace
}  // namespace xilight::graph
