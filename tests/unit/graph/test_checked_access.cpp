// Checked recording without a GPU: undeclared_use() is what PassContext asks
// before handing out a physical handle, so its messages are the ones a pass
// that touches what it did not declare gets. Also the errors of a frame
// that would record nothing and of compile options without a memory oracle.
#include "frame.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

struct Recorded {
    Graph graph;
    ImageHandle img_v0, img_v1, other;
    BufferHandle buf;
};

// 'p' reads buffer 'buf' and overwrites image 'img' (version 0 to 1);
// image 'other' belongs to the graph but not to the pass.
Recorded recorded() {
    Recorded r;
    r.img_v0 = r.graph.import_image({.desc = {"img", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    r.other = r.graph.import_image({.desc = {"other", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    r.buf = r.graph.import_buffer({.desc = {"buf", 64}});
    r.graph.add_pass("p", PassKind::compute, [&](PassBuilder& b) {
        b.read(r.buf, Usage::storage_read_compute);
        r.img_v1 = b.write(r.img_v0, Usage::storage_read_write_compute);
    }, nothing);
    r.graph.add_pass("q", PassKind::compute, [&](PassBuilder& b) {
        r.img_v1 = b.write(r.img_v1, Usage::storage_read_write_compute);
    }, nothing);
    return r;
}

std::string check(const Recorded& r, std::uint32_t graph_id, std::uint32_t resource, std::uint32_t version,
                  bool is_image) {
    return undeclared_use(r.graph, r.graph.passes()[0], graph_id, resource, version, is_image);
}

TEST(CheckedAccess, DeclaredUsesPassAtTheVersionsReadOrMade) {
    const Recorded r = recorded();
    const std::uint32_t id = r.graph.id();
    EXPECT_EQ(check(r, id, r.img_v0.index, 0, true), "");  // the version it overwrites
    EXPECT_EQ(check(r, id, r.img_v1.index, 1, true), "");  // the version it makes
    EXPECT_EQ(check(r, id, r.buf.index, 0, false), "");
}

TEST(CheckedAccess, AnUndeclaredResourceIsNamedWithThePass) {
    const Recorded r = recorded();
    EXPECT_EQ(check(r, r.graph.id(), r.other.index, 0, true), "pass 'p' records with image 'other', which it did not declare");
    EXPECT_EQ(check(r, r.graph.id(), 42, 0, true), "pass 'p' records with image #42, which it did not declare");
}

TEST(CheckedAccess, AnotherVersionOfADeclaredResourceIsRefused) {
    const Recorded r = recorded();
    // Version 2 is made by 'q': 'p' must not see it (nor a barrier for it).
    EXPECT_EQ(check(r, r.graph.id(), r.img_v0.index, 2, true),
              "pass 'p' records with version 2 of image 'img', which it neither reads nor writes");
}

TEST(CheckedAccess, AHandleFromAnotherGraphIsRefusedEvenWhenItsIndexExists) {
    const Recorded r = recorded();
    Graph other;
    const ImageHandle foreign = other.create_image({"foreign", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ASSERT_EQ(foreign.index, r.img_v0.index);
    EXPECT_EQ(check(r, foreign.graph, foreign.index, 0, true), "pass 'p' records with a handle from another graph (image #0)");
    EXPECT_EQ(check(r, 0, 0, 0, false), "pass 'p' records with a handle from another graph (buffer #0)");
}

TEST(CheckedAccess, AHandleOfTheWrongTypeNamesWhatItPointsAt) {
    const Recorded r = recorded();
    // A buffer handle made by hand with an image's index: not 'buffer 'img''.
    EXPECT_EQ(check(r, r.graph.id(), r.img_v0.index, 0, false),
              "pass 'p' records with a buffer handle to image 'img'");
}

TEST(EmptyFrames, AGraphWithoutPassesIsAnError) {
    Graph g;
    try {
        compile(g, testing::fake_device());
        FAIL() << "compile() accepted a graph without passes";
    } catch (const GraphError& e) {
        EXPECT_EQ(e.problems(), std::vector<std::string>{"the graph has no passes"});
    }
}

TEST(EmptyFrames, CompilingWithoutAMemoryOracleIsAnError) {
    Recorded r = recorded();
    for (bool alias : {true, false}) {
        try {
            compile(r.graph, CompileOptions{.alias_memory = alias});
            FAIL() << "compile() accepted options without a memory oracle";
        } catch (const GraphError& e) {
            EXPECT_EQ(e.problems(), std::vector<std::string>{
                                        "CompileOptions::memory is not set: compile() needs a memory oracle to plan "
                                        "the graph's memory (ExecutableGraph passes the device's; tests pass a formula)"});
        }
    }
}

}  // namespace
}  // namespace xilight::graph
