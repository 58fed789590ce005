// host_write buffers: transients the engine fills from the host between
// recording a frame and submitting it, so their version 0 is valid to read;
// one copy per frame in flight, in host-visible memory of their own.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

TEST(HostWrite, VersionZeroIsReadableAndTheBufferLivesInHostVisibleMemoryOfItsOwn) {
    Graph g;
    BufferHandle uniforms = g.create_buffer({.name = "uniforms", .size = 256, .host = HostAccess::write});
    BufferHandle scratch = g.create_buffer({"scratch", 256});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("fill_scratch", PassKind::compute,
               [&](PassBuilder& b) { scratch = b.write(scratch, Usage::storage_write_compute); }, nothing);
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        b.read(scratch, Usage::storage_read_fragment);
        b.read(uniforms, Usage::uniform_read);
        out = b.color_attachment(out);
    }, nothing);
    ASSERT_TRUE(validate(g).empty()) << validate(g)[0];
    const CompiledPlan plan = compile(g, testing::fake_device(true));
    const ResourcePlan& u = plan.resources[uniforms.index];
    ASSERT_NE(u.block, invalid_index);
    EXPECT_TRUE(plan.blocks[u.block].host_visible);
    EXPECT_EQ(plan.blocks[u.block].resources, std::vector<std::uint32_t>{uniforms.index}) << "never aliased";
    EXPECT_FALSE(plan.blocks[plan.resources[scratch.index].block].host_visible);
    // The host's writes are made visible by the submission itself, and the host
    // writes only after waiting for the frame that last read this copy: no
    // barrier at all.
    const std::string text = barrier_plan_text(g, plan);
    EXPECT_EQ(text.find("buffer 'uniforms'"), std::string::npos) << text;
}

TEST(HostWrite, AnotherTransientReadBeforeItIsWrittenIsStillAnError) {
    Graph g;
    BufferHandle plain = g.create_buffer({"plain", 256});
    g.add_pass("read", PassKind::compute, [&](PassBuilder& b) {
        b.read(plain, Usage::uniform_read_compute);
        b.set_side_effects();
    }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'read': reads buffer 'plain', which is never written before "
                                                    "it nor imported"});
}

TEST(HostWrite, IsATransientOnly) {
    // A persistent resource has one copy, which the host could not fill
    // while the previous frame reads it.
    Graph g;
    BufferHandle p = g.create_persistent_buffer({.name = "p", .size = 64, .host = HostAccess::write});
    g.add_pass("read", PassKind::compute, [&](PassBuilder& b) {
        b.read(p, Usage::uniform_read_compute);
        b.set_side_effects();
    }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"buffer 'p' is host_write, so it must be a transient (one copy per "
                                                    "frame in flight)"});
}

}  // namespace
}  // namespace xilight::graph
