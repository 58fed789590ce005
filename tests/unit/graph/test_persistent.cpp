// Resources whose state crosses executions: persistent resources, their
// history, and tracked imports. Their first barrier takes its source from the
// state the previous execution left ("src tracked"), and the plan records the
// state each one ends in (ResourcePlan::end_states).
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>


namespace xilight::graph {
namespace {

using testing::nothing;

constexpr VkFormat rgba32f = VK_FORMAT_R32G32B32A32_SFLOAT;

const ResourceState compute_wrote{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                  VK_IMAGE_LAYOUT_GENERAL};

TEST(Persistent, UpdatedFromItsPreviousVersionStartsFromTheTrackedState) {
    Graph g;
    ImageHandle accum = g.create_persistent_image({"accum", rgba32f, {8, 8}});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("accumulate", PassKind::compute,
               [&](PassBuilder& b) { accum = b.write(accum, Usage::storage_read_write_compute); }, nothing);
    g.add_pass("display", PassKind::graphics, [&](PassBuilder& b) {
        b.read(accum, Usage::sampled_fragment);
        out = b.color_attachment(out);
    }, nothing);
    // Reading version 0 is allowed: it is what the last execution left.
    EXPECT_TRUE(validate(g).empty());
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'accumulate' (compute)\n"
              "  image 'accum' tracked -> GENERAL | src tracked"
              " | dst COMPUTE_SHADER SHADER_STORAGE_READ|SHADER_STORAGE_WRITE\n"
              "pass 'display' (graphics)\n"
              "  image 'accum' GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
              " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
              "  image 'out' UNDEFINED -> ATTACHMENT_OPTIMAL | src NONE NONE"
              " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n");
    // The next execution's first barrier must wait for this one's sampling
    // and move the image out of READ_ONLY_OPTIMAL.
    const ResourcePlan& p = plan.resources[accum.index];
    EXPECT_EQ(p.end_states, (std::vector<ResourceState>{
                                {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL}}));
    EXPECT_TRUE(plan.resources[out.index].end_states.empty()) << "an untracked import has no end states";
}

TEST(Persistent, LivesThroughTheWholeExecutionInABlockOfItsOwnWithTransferDstForTheFirstClear) {
    Graph g;
    ImageHandle scratch = g.create_image({"scratch", rgba32f, {8, 8}});
    ImageHandle kept = g.create_persistent_image({"kept", rgba32f, {8, 8}});
    g.add_pass("make_scratch", PassKind::compute,
               [&](PassBuilder& b) { scratch = b.write(scratch, Usage::storage_write_compute); }, nothing);
    g.add_pass("into_kept", PassKind::compute, [&](PassBuilder& b) {
        b.read(scratch, Usage::sampled_compute);
        kept = b.write(kept, Usage::storage_write_compute);
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    const ResourcePlan& p = plan.resources[kept.index];
    EXPECT_EQ(p.first_use, 0u);
    EXPECT_EQ(p.last_use, 2u) << "to the end of the execution: the next one starts from it";
    EXPECT_EQ(p.image_usage, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    ASSERT_NE(p.block, invalid_index);
    EXPECT_EQ(plan.blocks[p.block].resources, std::vector<std::uint32_t>{kept.index});
}

TEST(Persistent, APassThatOnlyWritesAPersistentResourceIsKept) {
    Graph g;
    BufferHandle counter = g.create_persistent_buffer({"counter", 16});
    ImageHandle unused = g.create_persistent_image({"unused", rgba32f, {8, 8}});
    g.add_pass("count", PassKind::compute,
               [&](PassBuilder& b) { counter = b.write(counter, Usage::storage_read_write_compute); }, nothing);
    g.add_pass("only_reads", PassKind::compute, [&](PassBuilder& b) { b.read(unused, Usage::sampled_compute); }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(testing::pass_names(g, plan), std::vector<std::string>{"count"});
    ASSERT_EQ(plan.culled.size(), 1u);
    EXPECT_EQ(g.passes()[plan.culled[0].pass].name, "only_reads");
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'count' (compute)\n"
              "  buffer 'counter' | src tracked | dst COMPUTE_SHADER SHADER_STORAGE_READ|SHADER_STORAGE_WRITE\n"
              "culled 'only_reads': it writes nothing and is not marked as having side effects\n");
    EXPECT_EQ(plan.resources[counter.index].end_states,
              (std::vector<ResourceState>{{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED}}));
    EXPECT_EQ(plan.resources[counter.index].buffer_usage,
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

TEST(Persistent, EndStatesAreKeptPerSubresourceAndUntouchedOnesStayUnknown) {
    Graph g;
    ImageHandle probes = g.create_persistent_image({.name = "probes", .format = rgba32f, .extent = {8, 8},
                                                    .array_layers = 3});
    g.add_pass("update_one", PassKind::compute, [&](PassBuilder& b) {
        probes = b.write(probes, Usage::storage_read_write_compute, {.range = Subresources::layer(1)});
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'update_one' (compute)\n"
              "  image 'probes' [layer 1] tracked -> GENERAL | src tracked"
              " | dst COMPUTE_SHADER SHADER_STORAGE_READ|SHADER_STORAGE_WRITE\n");
    // Layers 0 and 2 keep whatever state an earlier execution left them in.
    EXPECT_EQ(plan.resources[probes.index].end_states, (std::vector<ResourceState>{{}, compute_wrote, {}}));
}

TEST(History, PingPongReadsThePreviousExecutionWhileWritingThisOne) {
    Graph g;
    ImageHandle lit = g.create_persistent_image({"lit", rgba32f, {8, 8}});
    const ImageHandle previous = g.history(lit);
    EXPECT_EQ(g.history(lit), previous) << "one history per persistent resource";
    EXPECT_EQ(g.resources()[previous.index].lifetime, Lifetime::history);
    EXPECT_EQ(g.resources()[previous.index].history_of, lit.index);
    EXPECT_EQ(g.resources()[lit.index].history, previous.index);
    g.add_pass("shade", PassKind::compute, [&](PassBuilder& b) {
        b.read(previous, Usage::sampled_compute);
        lit = b.write(lit, Usage::storage_write_compute);
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'shade' (compute)\n"
              "  image 'lit' tracked -> GENERAL | src tracked | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "  image 'lit (history)' tracked -> READ_ONLY_OPTIMAL | src tracked"
              " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n");
    EXPECT_EQ(plan.resources[lit.index].end_states, std::vector<ResourceState>{compute_wrote});
    EXPECT_EQ(plan.resources[previous.index].end_states,
              (std::vector<ResourceState>{
                  {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL}}));
    // The two are the same two physical copies: one block (the executor makes
    // both copies of it), created with the usage of both roles.
    EXPECT_EQ(plan.resources[previous.index].block, invalid_index);
    EXPECT_EQ(plan.resources[lit.index].image_usage, plan.resources[previous.index].image_usage);
    EXPECT_EQ(plan.resources[lit.index].image_usage,
              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
}

TEST(History, WritingItIsRefused) {
    Graph g;
    ImageHandle lit = g.create_persistent_image({"lit", rgba32f, {8, 8}});
    ImageHandle previous = g.history(lit);
    g.add_pass("scribble", PassKind::compute,
               [&](PassBuilder& b) { previous = b.write(previous, Usage::storage_write_compute); }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'scribble': writes image 'lit (history)', which is read-only: "
                                                    "write its persistent resource instead"});
}

TEST(History, ReadingVersionZeroOfAPersistentResourceWithAHistoryIsRefused) {
    // The copy version 0 would be is the one written two executions ago.
    Graph g;
    ImageHandle lit = g.create_persistent_image({"lit", rgba32f, {8, 8}});
    g.history(lit);
    g.add_pass("accumulate", PassKind::compute,
               [&](PassBuilder& b) { lit = b.write(lit, Usage::storage_read_write_compute); }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'accumulate': reads version 0 of image 'lit', which is "
                                                    "undefined because the resource has a history: read its history, "
                                                    "or write it first"});
}

TEST(History, OnlyPersistentResourcesOfThisGraphHaveOne) {
    Graph g;
    const ImageHandle transient = g.create_image({"transient", rgba32f, {8, 8}});
    const BufferHandle persistent_buffer = g.create_persistent_buffer({"buffer", 64});
    Graph other;
    const ImageHandle foreign = other.create_persistent_image({"foreign", rgba32f, {8, 8}});
    auto message = [](const auto& call) {
        try {
            call();
        } catch (const GraphError& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    EXPECT_EQ(message([&] { g.history(transient); }), "history: 'transient' is not a persistent image");
    EXPECT_EQ(message([&] { g.history(ImageHandle{persistent_buffer.index, 0, g.id()}); }),
              "history: 'buffer' is not a persistent image");
    EXPECT_EQ(message([&] { g.history(ImageHandle{9, 0, g.id()}); }), "history: resource #9 is not a persistent image");
    EXPECT_EQ(message([&] { g.history(foreign); }), "history: the handle is from another graph");
    EXPECT_NO_THROW(g.history(persistent_buffer));
}

TEST(Tracked, AnImportWithATrackedStateStartsFromItAndReportsWhereItEnds) {
    TrackedState state;
    Graph g;
    ImageHandle probe = g.import_image({.desc = {"probe", rgba32f, {8, 8}},
                                        // Ignored when tracked: the state comes from `state` at record time.
                                        .initial = state_after(Usage::transfer_dst),
                                        .final = state_after(Usage::sampled_fragment),
                                        .tracked = &state});
    g.add_pass("relight", PassKind::compute,
               [&](PassBuilder& b) { probe = b.write(probe, Usage::storage_read_write_compute); }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'relight' (compute)\n"
              "  image 'probe' tracked -> GENERAL | src tracked"
              " | dst COMPUTE_SHADER SHADER_STORAGE_READ|SHADER_STORAGE_WRITE\n"
              "after the graph\n"
              "  image 'probe' GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
              " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n");
    // What the next user of the image (this graph or another) starts from: the final state.
    EXPECT_EQ(plan.resources[probe.index].end_states,
              (std::vector<ResourceState>{
                  {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL}}));
    EXPECT_TRUE(state.subresources.empty()) << "compiling does not touch the engine's state";
}

TEST(Lifetimes, OnlyTransientsAreExported) {
    Graph g;
    ImageHandle kept = g.create_persistent_image({"kept", rgba32f, {8, 8}});
    ImageHandle engine = g.import_image({.desc = {"engine", rgba32f, {8, 8}}});
    g.add_pass("write", PassKind::compute, [&](PassBuilder& b) {
        kept = b.write(kept, Usage::storage_write_compute);
        engine = b.write(engine, Usage::storage_write_compute);
    }, nothing);
    g.export_image(kept, Usage::transfer_src);
    g.export_image(engine, Usage::transfer_src);
    EXPECT_EQ(validate(g),
              (std::vector<std::string>{
                  "image 'kept' is a persistent resource; only transients are exported (the others outlive the graph "
                  "already)",
                  "image 'engine' is an imported resource; only transients are exported (the others outlive the "
                  "graph already)"}));
}

}  // namespace
}  // namespace xilight::graph
