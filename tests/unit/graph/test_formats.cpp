// check_formats(): every image the graph makes must support, in its format,
// what its uses (and the graph itself) do with it. A fake oracle stands in
// for vkGetPhysicalDeviceFormatProperties2.
#include "frame.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

constexpr VkFormatFeatureFlags2 everything =
    VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT |
    VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT |
    VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT;

// Like most devices: no storage on sRGB formats. R32_SFLOAT here cannot be
// a transfer destination, to show what the graph itself needs.
VkFormatFeatureFlags2 fake_formats(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8G8B8A8_SRGB: return everything & ~VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT;
    case VK_FORMAT_R32_SFLOAT: return everything & ~VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT;
    default: return everything;
    }
}

std::vector<std::string> format_problems(const Graph& g) {
    const std::vector<bool> kept(g.passes().size(), true);
    return check_formats(g, plan_lifetimes(g, order_passes(g, kept)), fake_formats);
}

TEST(Formats, StorageOnAnSrgbFormatNamesTheResourceTheFormatAndEveryPassThatNeedsIt) {
    Graph g;
    ImageHandle lit = g.create_image({"lit", VK_FORMAT_R8G8B8A8_SRGB, {8, 8}});
    ImageHandle fine = g.create_image({"fine", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}});
    g.add_pass("shade", PassKind::compute, [&](PassBuilder& b) {
        lit = b.write(lit, Usage::storage_write_compute);
        fine = b.write(fine, Usage::storage_write_compute);
    }, nothing);
    g.add_pass("tweak", PassKind::compute, [&](PassBuilder& b) {
        lit = b.write(lit, Usage::storage_read_write_compute);
        b.read(fine, Usage::sampled_compute);
    }, nothing);
    g.export_image(lit, Usage::sampled_fragment);
    const std::vector<std::string> expected = {
        "image 'lit' (R8G8B8A8_SRGB): the device cannot use this format as a storage image (storage_write_compute in "
        "pass 'shade', storage_read_write_compute in pass 'tweak')"};
    EXPECT_EQ(format_problems(g), expected);
    try {
        compile(g, {.memory = testing::fake_memory, .formats = fake_formats});
        FAIL() << "compile() accepted a storage use of an sRGB format";
    } catch (const GraphError& e) {
        EXPECT_EQ(e.problems(), expected);
    }
    EXPECT_NO_THROW(compile(g, testing::fake_device())) << "without a format oracle nothing is checked";
}

TEST(Formats, WhatTheGraphItselfNeedsIsCheckedToo) {
    // A persistent image is cleared before its first use: a transfer destination.
    Graph g;
    ImageHandle kept = g.create_persistent_image({"kept", VK_FORMAT_R32_SFLOAT, {8, 8}});
    g.add_pass("update", PassKind::compute,
               [&](PassBuilder& b) { kept = b.write(kept, Usage::storage_read_write_compute); }, nothing);
    EXPECT_EQ(format_problems(g), std::vector<std::string>{"image 'kept' (R32_SFLOAT): the device cannot use this format "
                                                           "as a transfer destination (the graph itself)"});
}

TEST(Formats, ExtraUsageIsCheckedAndNamed) {
    Graph g;
    ImageHandle img = g.create_image({.name = "img", .format = VK_FORMAT_R8G8B8A8_SRGB, .extent = {8, 8},
                                      .extra_usage = VK_IMAGE_USAGE_STORAGE_BIT});
    g.add_pass("sample", PassKind::compute, [&](PassBuilder& b) {
        img = b.write(img, Usage::transfer_dst);
        b.set_side_effects();
    }, nothing);
    EXPECT_EQ(format_problems(g), std::vector<std::string>{"image 'img' (R8G8B8A8_SRGB): the device cannot use this "
                                                           "format as a storage image (ImageDesc::extra_usage)"});
}

TEST(Formats, ImportsAndUnusedImagesAreNotChecked) {
    // The engine made its imports; an image no kept pass uses is never created.
    Graph g;
    ImageHandle engine = g.import_image({.desc = {"engine", VK_FORMAT_R8G8B8A8_SRGB, {8, 8}}});
    ImageHandle unused = g.create_image({"unused", VK_FORMAT_R8G8B8A8_SRGB, {8, 8}});
    g.add_pass("write_engine", PassKind::compute,
               [&](PassBuilder& b) { engine = b.write(engine, Usage::storage_write_compute); }, nothing);
    g.add_pass("write_unused", PassKind::compute,
               [&](PassBuilder& b) { unused = b.write(unused, Usage::storage_write_compute); }, nothing);
    const CompiledPlan plan = compile(g, {.memory = testing::fake_memory, .formats = fake_formats});
    ASSERT_EQ(plan.culled.size(), 1u);
    EXPECT_EQ(g.passes()[plan.culled[0].pass].name, "write_unused");
}

}  // namespace
}  // namespace xilight::graph
