// The usage vocabulary: which pass kinds each named usage is allowed in
// (decided by its pipeline stages), the barriers the newer usages get, and
// custom usages declared as (stages, access, layout).
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

#include <set>

namespace xilight::graph {
namespace {

using testing::nothing;

constexpr Usage named_usages[] = {
    Usage::color_attachment,      Usage::depth_attachment,           Usage::depth_read,
    Usage::resolve_attachment,    Usage::sampled_vertex,             Usage::sampled_fragment,
    Usage::sampled_compute,       Usage::storage_read_vertex,        Usage::storage_read_fragment,
    Usage::storage_write_fragment, Usage::storage_read_write_fragment, Usage::storage_read_compute,
    Usage::storage_write_compute, Usage::storage_read_write_compute, Usage::uniform_read,
    Usage::uniform_read_compute,  Usage::vertex_input,               Usage::indirect_read,
    Usage::transfer_src,          Usage::transfer_dst,
};

TEST(Usages, EachNamedUsageIsAllowedInThePassKindsItsStagesRunIn) {
    const std::set<Usage> graphics = {
        Usage::color_attachment,       Usage::depth_attachment,           Usage::depth_read,
        Usage::resolve_attachment,     Usage::sampled_vertex,             Usage::sampled_fragment,
        Usage::storage_read_vertex,    Usage::storage_read_fragment,      Usage::storage_write_fragment,
        Usage::storage_read_write_fragment, Usage::uniform_read,          Usage::vertex_input,
        Usage::indirect_read};
    // Compute passes also dispatch indirectly and may copy and clear.
    const std::set<Usage> compute = {Usage::sampled_compute,         Usage::storage_read_compute,
                                     Usage::storage_write_compute,   Usage::storage_read_write_compute,
                                     Usage::uniform_read_compute,    Usage::indirect_read,
                                     Usage::transfer_src,            Usage::transfer_dst};
    const std::set<Usage> transfer = {Usage::transfer_src, Usage::transfer_dst};
    for (Usage usage : named_usages) {
        const std::string name(usage_info(usage).name);
        EXPECT_EQ(testing::usage_allowed(usage, PassKind::graphics), graphics.count(usage) == 1) << name << " in a graphics pass";
        EXPECT_EQ(testing::usage_allowed(usage, PassKind::compute), compute.count(usage) == 1) << name << " in a compute pass";
        EXPECT_EQ(testing::usage_allowed(usage, PassKind::transfer), transfer.count(usage) == 1) << name << " in a transfer pass";
    }
}

TEST(Usages, TheTableIsConsistent) {
    for (Usage usage : named_usages) {
        const UsageInfo& info = usage_info(usage);
        const std::string name(info.name);
        EXPECT_NE(info.stages, VK_PIPELINE_STAGE_2_NONE) << name;
        EXPECT_NE(info.image_usage | info.buffer_usage, 0u) << name;
        if (info.image_usage != 0) {
            EXPECT_NE(info.layout, VK_IMAGE_LAYOUT_UNDEFINED) << name;
        }
        const VkAccessFlags2 writes = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
        EXPECT_EQ(info.writes, (info.access & writes) != 0) << name << ": a usage writes exactly when its access does";
        EXPECT_EQ(state_after(usage), (ResourceState{info.stages, info.access, info.layout})) << name;
        // Plans name every stage and access (an unnamed bit would print as a number).
        EXPECT_EQ(stage_names(info.stages).find_first_of("0123456789"), std::string::npos) << name;
        EXPECT_EQ(access_names(info.access).find_first_of("0123456789"), std::string::npos) << name;
    }
}

TEST(Usages, ATransferInAGraphicsPassIsRefused) {
    // A graphics pass records inside vkCmdBeginRendering, where copies cannot run.
    Graph g;
    ImageHandle colour = g.import_image({.desc = {"colour", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    ImageHandle staging = g.import_image({.desc = {"staging", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("blit", PassKind::graphics, [&](PassBuilder& b) {
        colour = b.color_attachment(colour);
        staging = b.write(staging, Usage::transfer_dst);
    }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'blit': transfer_dst of image 'staging' is not allowed in a "
                                                    "graphics pass"});
}

TEST(Usages, HostReadAndPresentDescribeExportsOnly) {
    Graph g;
    BufferHandle buf = g.import_buffer({.desc = {"readback", 64}});
    ImageHandle swapchain = g.import_image({.desc = {"swapchain", VK_FORMAT_B8G8R8A8_UNORM, {8, 8}}});
    g.add_pass("p", PassKind::transfer, [&](PassBuilder& b) {
        b.read(buf, Usage::host_read);
        b.read(swapchain, Usage::present);
        b.set_side_effects();
    }, nothing);
    EXPECT_EQ(validate(g), (std::vector<std::string>{"pass 'p': host_read of buffer 'readback' is only valid as an export",
                                                     "pass 'p': present of image 'swapchain' is only valid as an export"}));
}

// Compute writes a buffer; `reader` uses it as `usage`. The reader's barrier.
std::string barrier_before_reader(Usage usage, PassKind kind) {
    Graph g;
    BufferHandle buf = g.create_buffer({"buf", 256});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("produce", PassKind::compute, [&](PassBuilder& b) { buf = b.write(buf, Usage::storage_write_compute); },
               nothing);
    g.add_pass("reader", kind, [&](PassBuilder& b) {
        b.read(buf, usage);
        if (kind == PassKind::graphics) out = b.color_attachment(out);
        b.set_side_effects();
    }, nothing);
    const std::string text = barrier_plan_text(g, compile(g, testing::fake_device()));
    return text.substr(text.find("pass 'reader'"));
}

TEST(Usages, UniformIndirectAndVertexReadsWaitAtTheirOwnStages) {
    EXPECT_EQ(barrier_before_reader(Usage::uniform_read_compute, PassKind::compute),
              "pass 'reader' (compute)\n"
              "  buffer 'buf' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER UNIFORM_READ\n");
    EXPECT_EQ(barrier_before_reader(Usage::indirect_read, PassKind::compute),
              "pass 'reader' (compute)\n"
              "  buffer 'buf' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst DRAW_INDIRECT INDIRECT_COMMAND_READ\n");
    const std::string vertex = barrier_before_reader(Usage::vertex_input, PassKind::graphics);
    EXPECT_NE(vertex.find("  buffer 'buf' | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
                          " | dst VERTEX_INPUT INDEX_READ|VERTEX_ATTRIBUTE_READ\n"),
              std::string::npos)
        << vertex;
}

TEST(Usages, FragmentShadersWriteStorageAndVertexShadersSample) {
    Graph g;
    ImageHandle height = g.import_image({.desc = {"height", VK_FORMAT_R32_SFLOAT, {8, 8}},
                                         .initial = state_after(Usage::transfer_dst)});
    ImageHandle splat = g.create_image({"splat", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    BufferHandle sum = g.import_buffer({.desc = {"sum", 64}});
    g.add_pass("terrain", PassKind::graphics, [&](PassBuilder& b) {
        b.read(height, Usage::sampled_vertex);
        splat = b.write(splat, Usage::storage_write_fragment);
        out = b.color_attachment(out);
    }, nothing);
    g.add_pass("reduce", PassKind::compute, [&](PassBuilder& b) {
        b.read(splat, Usage::storage_read_compute);
        sum = b.write(sum, Usage::storage_write_compute);
    }, nothing);
    const std::string text = barrier_plan_text(g, compile(g, testing::fake_device()));
    EXPECT_NE(text.find("  image 'height' TRANSFER_DST_OPTIMAL -> READ_ONLY_OPTIMAL | src ALL_TRANSFER TRANSFER_WRITE"
                        " | dst VERTEX_SHADER SHADER_SAMPLED_READ\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("pass 'reduce' (compute)\n"
                        "  image 'splat' GENERAL -> GENERAL | src FRAGMENT_SHADER SHADER_STORAGE_WRITE"
                        " | dst COMPUTE_SHADER SHADER_STORAGE_READ\n"),
              std::string::npos)
        << text;
}

UsageInfo sampled_in_fragment(std::string_view name) {
    return {.name = name, .stages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
            .access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, .layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            .image_usage = VK_IMAGE_USAGE_SAMPLED_BIT};
}

TEST(CustomUsages, AreSynchronizedByTheirOwnStagesAccessAndLayout) {
    Graph g;
    ImageHandle lut = g.create_image({"lut", VK_FORMAT_R32_SFLOAT, {8, 8}});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    const UsageInfo written_by_compute{.name = "bake", .stages = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                       .access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                       .layout = VK_IMAGE_LAYOUT_GENERAL, .writes = true,
                                       .image_usage = VK_IMAGE_USAGE_STORAGE_BIT, .reads = false};
    g.add_pass("bake", PassKind::compute, [&](PassBuilder& b) {
        const ImageHandle before = lut;
        lut = b.access(lut, written_by_compute);
        EXPECT_EQ(lut.version, before.version + 1) << "a custom write makes a version";
    }, nothing);
    g.add_pass("shade", PassKind::graphics, [&](PassBuilder& b) {
        const std::string name = "lut_lookup";  // gone after setup: the graph keeps its own copy of the name
        EXPECT_EQ(b.access(lut, sampled_in_fragment(name)), lut) << "a custom read makes none";
        out = b.color_attachment(out);
    }, nothing);
    const CompiledPlan plan = compile(g, testing::fake_device());
    EXPECT_EQ(g.passes()[1].uses[0].info().name, "lut_lookup");
    EXPECT_EQ(plan.resources[lut.index].image_usage, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    const std::string text = barrier_plan_text(g, plan);
    EXPECT_NE(text.find("pass 'shade' (graphics)\n"
                        "  image 'lut' GENERAL -> SHADER_READ_ONLY_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
                        " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"),
              std::string::npos)
        << text;
}

TEST(CustomUsages, NeedAStageAUsageFlagAndAStageThePassKindRuns) {
    Graph g;
    ImageHandle img = g.import_image({.desc = {"img", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    const UsageInfo no_stage{.name = "nothing", .image_usage = VK_IMAGE_USAGE_SAMPLED_BIT};
    const UsageInfo no_flag{.name = "no_flag", .stages = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            .access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, .layout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL};
    const UsageInfo unnamed = sampled_in_fragment("");  // shown as "custom"
    const std::pair<const char*, UsageInfo> passes[] = {{"p1", no_stage}, {"p2", no_flag}, {"p3", unnamed}};
    for (const auto& [name, info] : passes) {
        g.add_pass(name, PassKind::compute, [&](PassBuilder& b) {
            b.access(img, info);
            b.set_side_effects();
        }, nothing);
    }
    EXPECT_EQ(validate(g), (std::vector<std::string>{
                               "pass 'p1': the custom usage 'nothing' of image 'img' names no pipeline stage",
                               "pass 'p2': no_flag is not a usage for images (image 'img'): give its UsageInfo the "
                               "Vulkan usage flag it needs",
                               "pass 'p3': custom of image 'img' is not allowed in a compute pass"}));
}

TEST(CustomUsages, AreNeverAttachments) {
    // Attachments are bound by vkCmdBeginRendering from the attachment
    // functions' uses; a custom use claiming to be one is not.
    Graph g;
    ImageHandle img = g.import_image({.desc = {"img", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        UsageInfo info = usage_info(Usage::color_attachment);
        info.name = "my_attachment";
        img = b.access(img, info);
    }, nothing);
    EXPECT_FALSE(g.passes()[0].uses[0].info().attachment);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'draw': a graphics pass needs at least one attachment"});
}

}  // namespace
}  // namespace xilight::graph
