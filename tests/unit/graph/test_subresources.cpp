// Uses of parts of an image (mip levels, array layers): barriers per
// subresource, merged into ranges where neighbours make the same transition,
// and the rules on ranges.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

ImageDesc array_desc(std::uint32_t mips, std::uint32_t layers) {
    return {.name = "arr", .format = VK_FORMAT_R32_SFLOAT, .extent = {8, 8}, .mip_levels = mips, .array_layers = layers};
}

TEST(Subresources, LayersWrittenOneByOneThenReadTogetherMergeIntoOneBarrier) {
    Graph g;
    ImageHandle arr = g.create_image(array_desc(1, 4));
    BufferHandle out = g.create_buffer({"out", 1024});
    g.export_buffer(out, Usage::host_read);
    for (std::uint32_t i = 0; i < 4; ++i) {
        g.add_pass("write_" + std::to_string(i), PassKind::compute, [&](PassBuilder& b) {
            arr = b.write(arr, Usage::storage_write_compute, {.range = Subresources::layer(i)});
        }, nothing);
    }
    g.add_pass("gather", PassKind::compute, [&](PassBuilder& b) {
        b.read(arr, Usage::sampled_compute);
        out = b.write(out, Usage::storage_write_compute);
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    // Each write discards only its own layer; the first waits for the
    // previous execution's sampling of the image's memory.
    std::string expected;
    for (int i = 0; i < 4; ++i) {
        expected += "pass 'write_" + std::to_string(i) + "' (compute)\n  image 'arr' [layer " + std::to_string(i) +
                    "] UNDEFINED -> GENERAL | src COMPUTE_SHADER NONE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n";
    }
    expected +=
        "pass 'gather' (compute)\n"
        "  image 'arr' GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
        " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
        "  buffer 'out' | src COMPUTE_SHADER|HOST SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
        "after the graph\n"
        "  buffer 'out' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst HOST HOST_READ\n";
    EXPECT_EQ(barrier_plan_text(g, plan), expected);
    ASSERT_EQ(plan.passes[4].before.images.size(), 1u);
    const VkImageSubresourceRange whole{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 4};
    const VkImageSubresourceRange& merged = plan.passes[4].before.images[0].range;
    EXPECT_EQ(std::tie(merged.baseMipLevel, merged.levelCount, merged.baseArrayLayer, merged.layerCount),
              std::tie(whole.baseMipLevel, whole.levelCount, whole.baseArrayLayer, whole.layerCount));
}

TEST(Subresources, AMipChainReadsOneLevelAndWritesTheNextInOnePass) {
    Graph g;
    ImageHandle chain = g.create_image({.name = "chain", .format = VK_FORMAT_R32_SFLOAT, .extent = {8, 8}, .mip_levels = 4});
    g.export_image(chain, Usage::sampled_fragment);
    g.add_pass("base", PassKind::transfer, [&](PassBuilder& b) {
        chain = b.write(chain, Usage::transfer_dst, {.range = Subresources::mip(0)});
    }, nothing);
    for (std::uint32_t i = 0; i < 3; ++i) {
        g.add_pass("down_" + std::to_string(i + 1), PassKind::compute, [&](PassBuilder& b) {
            b.read(chain, Usage::sampled_compute, {.range = Subresources::mip(i)});
            chain = b.write(chain, Usage::storage_write_compute, {.range = Subresources::mip(i + 1)});
        }, nothing);
    }
    ASSERT_TRUE(validate(g).empty()) << validate(g)[0];
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(barrier_plan_text(g, plan),
              "pass 'base' (transfer)\n"
              "  image 'chain' [mip 0] UNDEFINED -> TRANSFER_DST_OPTIMAL | src FRAGMENT_SHADER|COMPUTE_SHADER NONE"
              " | dst ALL_TRANSFER TRANSFER_WRITE\n"
              "pass 'down_1' (compute)\n"
              "  image 'chain' [mip 0] TRANSFER_DST_OPTIMAL -> READ_ONLY_OPTIMAL | src ALL_TRANSFER TRANSFER_WRITE"
              " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
              "  image 'chain' [mip 1] UNDEFINED -> GENERAL | src FRAGMENT_SHADER|COMPUTE_SHADER NONE"
              " | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "pass 'down_2' (compute)\n"
              "  image 'chain' [mip 1] GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
              " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
              "  image 'chain' [mip 2] UNDEFINED -> GENERAL | src FRAGMENT_SHADER|COMPUTE_SHADER NONE"
              " | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              "pass 'down_3' (compute)\n"
              "  image 'chain' [mip 2] GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
              " | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
              "  image 'chain' [mip 3] UNDEFINED -> GENERAL | src FRAGMENT_SHADER|COMPUTE_SHADER NONE"
              " | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
              // Levels already in READ_ONLY_OPTIMAL need only the fragment
              // stage added (chained after the compute reads); the last
              // level changes layout. Two ranges, because their sources differ.
              "after the graph\n"
              "  image 'chain' [mips 0-2] READ_ONLY_OPTIMAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER NONE"
              " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
              "  image 'chain' [mip 3] GENERAL -> READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
              " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n");
    EXPECT_TRUE(plan.culled.empty()) << "each partial write needs the one before it";
}

TEST(Subresources, RangesMergeAcrossLayersAndThenAcrossLevels) {
    // 2 mips x 4 layers: layers 0-1 filled by a transfer, layers 2-3 by a
    // compute pass, at every level. Reading everything needs two barriers,
    // each a block of layers over both levels.
    Graph g;
    ImageHandle arr = g.create_image(array_desc(2, 4));
    g.export_image(arr, Usage::sampled_fragment);
    g.add_pass("copy_half", PassKind::transfer, [&](PassBuilder& b) {
        arr = b.write(arr, Usage::transfer_dst, {.range = {0, all_remaining, 0, 2}});
    }, nothing);
    g.add_pass("compute_half", PassKind::compute, [&](PassBuilder& b) {
        arr = b.write(arr, Usage::storage_write_compute, {.range = {0, all_remaining, 2, 2}});
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    const std::string text = barrier_plan_text(g, plan);
    EXPECT_NE(text.find("after the graph\n"
                        "  image 'arr' [layers 0-1] TRANSFER_DST_OPTIMAL -> READ_ONLY_OPTIMAL"
                        " | src ALL_TRANSFER TRANSFER_WRITE | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
                        "  image 'arr' [layers 2-3] GENERAL -> READ_ONLY_OPTIMAL"
                        " | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"),
              std::string::npos)
        << text;
    for (const ImageBarrier& b : plan.final_barriers.images) EXPECT_EQ(b.range.levelCount, 2u);
}

TEST(Subresources, NeighboursWithDifferentSourcesStaySeparate) {
    // Alternate layers written by different kinds of pass: no two neighbours
    // share a transition, so every layer has its own barrier.
    Graph g;
    ImageHandle arr = g.create_image(array_desc(1, 4));
    g.export_image(arr, Usage::sampled_fragment);
    for (std::uint32_t i = 0; i < 4; ++i) {
        const bool copy = i % 2 == 0;
        g.add_pass("fill_" + std::to_string(i), copy ? PassKind::transfer : PassKind::compute, [&](PassBuilder& b) {
            arr = b.write(arr, copy ? Usage::transfer_dst : Usage::storage_write_compute, {.range = Subresources::layer(i)});
        }, nothing);
    }
    const CompiledPlan plan = compile(g, testing::fake_device());
    ASSERT_EQ(plan.final_barriers.images.size(), 4u);
    for (std::uint32_t i = 0; i < 4; ++i) {
        EXPECT_EQ(plan.final_barriers.images[i].range.baseArrayLayer, i);
        EXPECT_EQ(plan.final_barriers.images[i].range.layerCount, 1u);
    }
}

TEST(Subresources, APartialWriteNeedsThePassBeforeItButAWholeOneDoesNot) {
    Graph g;
    ImageHandle arr = g.create_image(array_desc(1, 2));
    g.export_image(arr, Usage::sampled_fragment);
    g.add_pass("whole", PassKind::compute, [&](PassBuilder& b) { arr = b.write(arr, Usage::storage_write_compute); }, nothing);
    g.add_pass("layer_0", PassKind::compute, [&](PassBuilder& b) {
        arr = b.write(arr, Usage::storage_write_compute, {.range = Subresources::layer(0)});
    }, nothing);
    g.add_pass("overwrite", PassKind::compute, [&](PassBuilder& b) { arr = b.write(arr, Usage::storage_write_compute); }, nothing);
    g.add_pass("layer_1", PassKind::compute, [&](PassBuilder& b) {
        arr = b.write(arr, Usage::storage_write_compute, {.range = Subresources::layer(1)});
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    // 'layer_1' keeps layer 0 from 'overwrite', which replaced everything
    // 'whole' and 'layer_0' made.
    EXPECT_EQ(testing::pass_names(g, plan), (std::vector<std::string>{"overwrite", "layer_1"}));
    EXPECT_EQ(plan.culled.size(), 2u);
}

TEST(Subresources, OneSubresourceUsedInTwoLayoutsOrWrittenTwiceInAPassIsRefused) {
    Graph g;
    ImageHandle arr = g.import_image({.desc = array_desc(1, 2)});
    g.add_pass("conflict", PassKind::compute, [&](PassBuilder& b) {
        b.read(arr, Usage::sampled_compute, {.range = Subresources::layer(0)});  // READ_ONLY_OPTIMAL
        arr = b.write(arr, Usage::storage_write_compute);                        // GENERAL, layer 0 too
    }, nothing);
    g.add_pass("twice", PassKind::compute, [&](PassBuilder& b) {
        b.write(arr, Usage::storage_write_compute, {.range = Subresources::layer(1)});
        b.write(arr, Usage::storage_write_compute, {.range = {0, all_remaining, 1, all_remaining}});
    }, nothing);
    EXPECT_EQ(validate(g), (std::vector<std::string>{
                               "pass 'conflict': uses image 'arr' in two ways that need different image layouts",
                               "pass 'twice': writes image 'arr' twice"}));
}

TEST(Subresources, RangesOutsideTheImageAreRefused) {
    Graph g;
    ImageHandle arr = g.import_image({.desc = array_desc(2, 4)});
    const std::vector<Subresources> bad = {
        Subresources::mip(2),       // no level 2
        Subresources::layer(4),     // no layer 4
        {0, 3, 0, all_remaining},   // three levels from 0
        {0, all_remaining, 3, 2},   // layers 3-4
        {0, 0, 0, all_remaining},   // no level at all
        {0, all_remaining, 1, 0},   // no layer at all
    };
    for (std::size_t i = 0; i < bad.size(); ++i) {
        g.add_pass("bad_" + std::to_string(i), PassKind::compute, [&](PassBuilder& b) {
            b.read(arr, Usage::sampled_compute, {.range = bad[i]});
            b.set_side_effects();
        }, nothing);
    }
    std::vector<std::string> expected;
    for (std::size_t i = 0; i < bad.size(); ++i) {
        expected.push_back("pass 'bad_" + std::to_string(i) + "': uses mip levels or layers of image 'arr' that it does not have");
    }
    EXPECT_EQ(validate(g), expected);
}

TEST(Subresources, AnAttachmentIsOneMipLevelAndAllOfAPasssAttachmentsHaveOneSizeAndLayerCount) {
    Graph g;
    ImageHandle colour = g.import_image({.desc = {.name = "colour", .format = VK_FORMAT_R8G8B8A8_UNORM,
                                                  .extent = {64, 64}, .mip_levels = 2, .array_layers = 6,
                                                  .type = ImageType::cube}});
    ImageHandle depth = g.import_image({.desc = {"depth", VK_FORMAT_D32_SFLOAT, {32, 32}}});
    g.add_pass("two_levels", PassKind::graphics, [&](PassBuilder& b) { colour = b.color_attachment(colour); }, nothing);
    // Level 1 of a 64x64 image is 32x32, like the depth image: allowed.
    g.add_pass("level_one", PassKind::graphics, [&](PassBuilder& b) {
        colour = b.color_attachment(colour, {}, Subresources::single(1, 2));
        depth = b.depth_attachment(depth);
    }, nothing);
    // Six layers (layered rendering) against a depth image of one.
    g.add_pass("layered", PassKind::graphics, [&](PassBuilder& b) {
        b.color_attachment(colour, {}, Subresources::mip(1));
        b.depth_attachment(depth);
    }, nothing);
    EXPECT_EQ(validate(g), (std::vector<std::string>{
                               "pass 'two_levels': attachment image 'colour' must name one mip level",
                               "pass 'layered': attachment image 'depth' has a different extent or layer count from the "
                               "pass's other attachments"}));
}

TEST(Subresources, BarrierTextNamesLevelsAndLayersTogether) {
    Graph g;
    ImageHandle arr = g.import_image({.desc = array_desc(3, 4)});
    g.add_pass("part", PassKind::compute, [&](PassBuilder& b) {
        arr = b.write(arr, Usage::storage_write_compute, {.range = {1, 2, 2, 1}});
    }, nothing);
    EXPECT_EQ(barrier_plan_text(g, compile(g, testing::fake_device())),
              "pass 'part' (compute)\n"
              "  image 'arr' [mips 1-2, layer 2] UNDEFINED -> GENERAL | src NONE NONE"
              " | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n");
}

}  // namespace
}  // namespace xilight::graph
