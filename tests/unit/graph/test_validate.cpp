// Validation: every mistake is reported, naming the pass and the resource.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace xilight::graph {
namespace {

using testing::nothing;

bool mentions(const std::vector<std::string>& problems, const std::string& a, const std::string& b) {
    return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
        return p.find(a) != std::string::npos && p.find(b) != std::string::npos;
    });
}

TEST(Validate, AShadowShapedGraphIsValid) { EXPECT_TRUE(validate(testing::shadow_shaped_graph().graph).empty()); }

TEST(Validate, ReadOfAResourceNeverWrittenNorImported) {
    Graph g;
    ImageHandle shadow = g.create_image({"shadow", VK_FORMAT_R32_SFLOAT, {64, 64}});
    ImageHandle out = g.create_image({"out", VK_FORMAT_R8G8B8A8_UNORM, {64, 64}});
    g.add_pass("forward", PassKind::graphics, [&](PassBuilder& b) {
        b.read(shadow, Usage::sampled_fragment);
        out = b.color_attachment(out);
    }, nothing);
    const auto problems = validate(g);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0], "pass 'forward': reads image 'shadow', which is never written before it nor imported");
}

TEST(Validate, LoadingAnAttachmentReadsIt) {
    Graph g;
    ImageHandle out = g.create_image({"out", VK_FORMAT_R8G8B8A8_UNORM, {64, 64}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) { b.color_attachment(out, AttachmentOps::keep()); }, nothing);
    EXPECT_TRUE(mentions(validate(g), "pass 'draw'", "image 'out', which is never written"));
}

TEST(Validate, UsageIncompatibleWithTheFormat) {
    Graph g;
    ImageHandle colour = g.create_image({"colour", VK_FORMAT_R8G8B8A8_UNORM, {64, 64}});
    ImageHandle depth = g.create_image({"depth", VK_FORMAT_D32_SFLOAT, {64, 64}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        b.depth_attachment(colour);
        b.color_attachment(depth);
    }, nothing);
    const auto problems = validate(g);
    EXPECT_TRUE(mentions(problems, "pass 'draw'", "depth_attachment of image 'colour' needs a depth format"));
    EXPECT_TRUE(mentions(problems, "pass 'draw'", "color_attachment of image 'depth' cannot use a depth format"));
}

TEST(Validate, UsageNotAllowedInThePassKindOrForTheResourceType) {
    Graph g;
    ImageHandle img = g.create_image({"img", VK_FORMAT_R32_SFLOAT, {8, 8}});
    BufferHandle buf = g.create_buffer({"buf", 256});
    g.add_pass("fill", PassKind::transfer, [&](PassBuilder& b) { img = b.write(img, Usage::transfer_dst); }, nothing);
    g.add_pass("blur", PassKind::graphics, [&](PassBuilder& b) {
        b.read(img, Usage::sampled_compute);
        b.read(buf, Usage::sampled_fragment);
    }, nothing);
    const auto problems = validate(g);
    EXPECT_TRUE(mentions(problems, "pass 'blur'", "sampled_compute of image 'img' is not allowed in a graphics pass"));
    EXPECT_TRUE(mentions(problems, "pass 'blur'", "sampled_fragment is not a usage for buffers (buffer 'buf')"));
    EXPECT_TRUE(mentions(problems, "pass 'blur'", "a graphics pass needs at least one attachment"));
}

TEST(Validate, DuplicateNames) {
    Graph g;
    ImageHandle a = g.create_image({"same", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle b = g.create_image({"same", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("pass", PassKind::transfer, [&](PassBuilder& pb) { a = pb.write(a, Usage::transfer_dst); }, nothing);
    g.add_pass("pass", PassKind::transfer, [&](PassBuilder& pb) { b = pb.write(b, Usage::transfer_dst); }, nothing);
    const auto problems = validate(g);
    EXPECT_TRUE(mentions(problems, "two passes are named 'pass'", ""));
    EXPECT_TRUE(mentions(problems, "two resources are named 'same'", ""));
}

TEST(Validate, StaleHandleAfterAWrite) {
    Graph g;
    const ImageHandle v0 = g.create_image({"shadow", VK_FORMAT_D32_SFLOAT, {64, 64}});
    ImageHandle v1, v2;
    g.add_pass("shadow_pass", PassKind::graphics, [&](PassBuilder& b) { v1 = b.depth_attachment(v0); }, nothing);
    g.add_pass("redraw", PassKind::graphics, [&](PassBuilder& b) { v2 = b.depth_attachment(v1, AttachmentOps::keep()); }, nothing);
    g.add_pass("late_reader", PassKind::compute, [&](PassBuilder& b) {
        b.read(v1, Usage::sampled_compute);  // v1 was replaced by v2 in 'redraw'
    }, nothing);
    EXPECT_EQ(v2.version, 2u);
    const auto problems = validate(g);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0],
              "pass 'late_reader': uses a stale handle to image 'shadow' (version 1, already overwritten by pass "
              "'redraw'); use the handle that write returned");
}

TEST(Validate, UnknownVersionAndBadHandles) {
    Graph g;
    ImageHandle img = g.create_image({"img", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("fill", PassKind::transfer, [&](PassBuilder& b) {
        b.write(ImageHandle{img.index, 7, g.id()}, Usage::transfer_dst);
        b.read(ImageHandle{42, 0, g.id()}, Usage::transfer_src);
    }, nothing);
    const auto problems = validate(g);
    EXPECT_TRUE(mentions(problems, "pass 'fill'", "version 7 of image 'img', which no pass makes"));
    EXPECT_TRUE(mentions(problems, "pass 'fill'", "handle to no resource (index 42)"));
}

TEST(Validate, AHandleFromAnotherGraphIsRefusedEvenWhenItsIndexExists) {
    Graph other;
    const ImageHandle foreign = other.create_image({"foreign", VK_FORMAT_R32_SFLOAT, {8, 8}});
    Graph g;
    ImageHandle img = g.create_image({"img", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("fill", PassKind::transfer, [&](PassBuilder& b) {
        img = b.write(img, Usage::transfer_dst);
        b.read(foreign, Usage::transfer_src);      // index 0 is 'img' here
        b.read(ImageHandle{}, Usage::transfer_src);  // never made by any graph
    }, nothing);
    const auto problems = validate(g);
    EXPECT_TRUE(mentions(problems, "pass 'fill': uses a handle from another graph (image #0; that graph's handles", ""));
    EXPECT_TRUE(mentions(problems, "pass 'fill': uses a handle from another graph", "a default-constructed handle"));
    EXPECT_EQ(g.resources()[img.index].versions, 2u) << "the foreign handle must not have made a version of 'img'";
}

TEST(Validate, AVersionUsedBeforeThePassThatMakesItIsAnError) {
    // Handles are plain values, so a pass can name a version a later pass
    // makes. That would need a reordering (or be a cycle): it is refused, so
    // that declaration order is always a valid execution order.
    Graph g;
    ImageHandle a = g.create_image({"a", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle b = g.create_image({"b", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("first", PassKind::compute, [&](PassBuilder& pb) {
        pb.read(ImageHandle{b.index, 1, g.id()}, Usage::sampled_compute);  // made by 'second'
        a = pb.write(a, Usage::storage_write_compute);
    }, nothing);
    g.add_pass("second", PassKind::compute, [&](PassBuilder& pb) {
        pb.read(a, Usage::sampled_compute);
        b = pb.write(b, Usage::storage_write_compute);
    }, nothing);
    const auto problems = validate(g);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0], "pass 'first': uses version 1 of image 'b' before pass 'second', declared after it, makes it");
}

TEST(Validate, AttachmentsOfDifferentExtents) {
    Graph g;
    ImageHandle c = g.create_image({"colour", VK_FORMAT_R8G8B8A8_UNORM, {64, 64}});
    ImageHandle d = g.create_image({"depth", VK_FORMAT_D32_SFLOAT, {32, 32}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        c = b.color_attachment(c);
        d = b.depth_attachment(d);
    }, nothing);
    EXPECT_TRUE(mentions(validate(g), "pass 'draw'", "attachment image 'depth' has a different extent"));
}

TEST(Validate, CompileThrowsWithEveryProblem) {
    Graph g;
    ImageHandle img = g.create_image({"img", VK_FORMAT_UNDEFINED, {0, 8}});
    g.add_pass("p", PassKind::compute, [&](PassBuilder& b) { b.read(img, Usage::sampled_compute); }, nothing);
    try {
        compile(g, testing::fake_device());
        FAIL() << "compile accepted an invalid graph";
    } catch (const GraphError& e) {
        EXPECT_EQ(e.problems().size(), 3u);
        EXPECT_NE(std::string(e.what()).find("image 'img' has no format"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("image 'img' has an empty extent"), std::string::npos);
    }
}

}  // namespace
}  // namespace xilight::graph

namespace xilight::graph {
namespace {

// A conditional pass may be off for an execution: what it makes of a
// transient then holds nothing, so another pass may not use it; a persistent
// resource keeps its contents, so reading it after the pass is what the
// switch is for. The plan text marks the pass.
TEST(Validate, AConditionalPassMayNotMakeATransientThatAnotherPassUses) {
    Graph g;
    ImageHandle temp = g.create_image({"temp", VK_FORMAT_R32_SFLOAT, {16, 16}});
    ImageHandle out = g.create_image({"out", VK_FORMAT_R32_SFLOAT, {16, 16}});
    g.add_pass("maybe", PassKind::compute, [&](PassBuilder& b) {
        b.set_conditional();
        temp = b.write(temp, Usage::storage_write_compute);
    }, testing::nothing);
    g.add_pass("after", PassKind::compute, [&](PassBuilder& b) {
        b.read(temp, Usage::storage_read_compute);
        out = b.write(out, Usage::storage_write_compute);
    }, testing::nothing);
    g.export_image(out, Usage::transfer_src);
    const auto problems = validate(g);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0], "pass 'after': uses image 'temp' as the conditional pass 'maybe' makes it, which holds "
                           "nothing when 'maybe' is off: make it persistent, or the pass unconditional");
}

TEST(Validate, AConditionalPassMayUpdateAPersistentResourceThatLaterPassesRead) {
    Graph g;
    ImageHandle state = g.create_persistent_image({"state", VK_FORMAT_R32_SFLOAT, {16, 16}});
    ImageHandle out = g.create_image({"out", VK_FORMAT_R32_SFLOAT, {16, 16}});
    g.add_pass("update", PassKind::compute, [&](PassBuilder& b) {
        b.set_conditional();
        state = b.write(state, Usage::storage_read_write_compute);
    }, testing::nothing);
    g.add_pass("show", PassKind::compute, [&](PassBuilder& b) {
        b.read(state, Usage::storage_read_compute);
        out = b.write(out, Usage::storage_write_compute);
    }, testing::nothing);
    g.export_image(out, Usage::transfer_src);
    EXPECT_EQ(validate(g), std::vector<std::string>{});
    const std::string text = barrier_plan_text(g, compile(g, testing::fake_device()));
    EXPECT_NE(text.find("pass 'update' (compute, conditional)"), std::string::npos) << text;
    EXPECT_NE(text.find("pass 'show' (compute)"), std::string::npos) << text;
}

}  // namespace
}  // namespace xilight::graph
