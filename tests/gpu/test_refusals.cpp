// What the executor refuses on a real device: a pass recording with a handle
// it did not declare (checked access), and a format the device cannot use
// the way the graph declares it (before anything is created).
#include "support.hpp"

#include "xilight/graph/graph.hpp"

#include <functional>
#include <string>

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D extent{8, 8};

// One pass that writes 'img' and 'buf'; what its callback does is `misuse`.
// 'other' is an engine image the graph knows but the pass did not declare.
struct Misuse {
    Graph graph;
    ImageHandle img, other;
    BufferHandle buf;
};

void declare(Misuse& m, const Image& other, const std::function<void(const PassContext&)>& misuse) {
    m.img = m.graph.create_image({"img", VK_FORMAT_R32_SFLOAT, extent});
    ImportedImage import;
    import.desc = {"other", VK_FORMAT_R32_SFLOAT, extent};
    import.image = other.image();
    m.other = m.graph.import_image(import);
    m.buf = m.graph.create_buffer({"buf", 64});
    m.graph.add_pass("p", PassKind::transfer, [&m](PassBuilder& b) {
        m.img = b.write(m.img, Usage::transfer_dst);
        m.buf = b.write(m.buf, Usage::transfer_dst);
        b.set_side_effects();
    }, misuse);
}

// Records one frame of `executable` into a command buffer that is never submitted.
std::string record_error(const gpu::Context& context, ExecutableGraph& executable) {
    ReusableCommands commands(context);
    try {
        commands.record([&](VkCommandBuffer cmd) { executable.record(cmd); });
    } catch (const GraphError& e) {
        return e.what();
    }
    return "";
}

TEST_F(GraphGpuTest, CheckedAccessRefusesHandlesThePassDidNotDeclare) {
    Graph foreign_graph;
    const ImageHandle foreign = foreign_graph.create_image({"foreign", VK_FORMAT_R32_SFLOAT, extent});
    struct Case {
        std::function<void(const Misuse&, const PassContext&)> misuse;
        std::string message;
    };
    const std::vector<Case> cases = {
        {[](const Misuse& m, const PassContext& pass) { pass.image(m.other); },
         "pass 'p' records with image 'other', which it did not declare"},
        {[](const Misuse& m, const PassContext& pass) { pass.view(ImageHandle{m.img.index, 5, m.img.graph}); },
         "pass 'p' records with version 5 of image 'img', which it neither reads nor writes"},
        {[&](const Misuse&, const PassContext& pass) { pass.view(foreign, Subresources::mip(0)); },
         "pass 'p' records with a handle from another graph (image #0)"},
        {[](const Misuse& m, const PassContext& pass) { pass.host_memory(BufferHandle{m.img.index, 0, m.img.graph}); },
         "pass 'p' records with a buffer handle to image 'img'"},
    };
    const Image other(context(), VK_FORMAT_R32_SFLOAT, extent, VK_IMAGE_USAGE_SAMPLED_BIT);
    for (const Case& c : cases) {
        Misuse m;
        declare(m, other, [&](const PassContext& pass) { c.misuse(m, pass); });
        ExecutableGraph executable(graph_device(), std::move(m.graph), {.checked_access = true});
        EXPECT_EQ(record_error(context(), executable), c.message);
        EXPECT_EQ(executable.frames_recorded(), 0u) << "a refused frame is not counted";
    }
}

TEST_F(GraphGpuTest, WithoutCheckedAccessAKnownHandleIsHandedOut) {
    // With the check off (ExecutableOptions::checked_access = false):
    // the undeclared image is returned, and gets no barrier.
    const Image other(context(), VK_FORMAT_R32_SFLOAT, extent, VK_IMAGE_USAGE_SAMPLED_BIT);
    VkImage seen = VK_NULL_HANDLE;
    Misuse m;
    declare(m, other, [&](const PassContext& pass) {
        seen = pass.image(m.other);
        vkCmdFillBuffer(pass.cmd, pass.buffer(m.buf), 0, VK_WHOLE_SIZE, 0);
    });
    ExecutableGraph executable(graph_device(), std::move(m.graph), {.checked_access = false});
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    EXPECT_EQ(seen, other.image());
    EXPECT_EQ(executable.frames_recorded(), 1u);
}

TEST_F(GraphGpuTest, AFormatTheDeviceCannotStoreToIsRefusedBeforeAnythingIsCreated) {
    VkFormatProperties3 three{.sType = VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
    VkFormatProperties2 two{.sType = VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, .pNext = &three};
    vkGetPhysicalDeviceFormatProperties2(context().physical_device(), VK_FORMAT_R8G8B8A8_SRGB, &two);
    if (three.optimalTilingFeatures & VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT) {
        GTEST_SKIP() << "this device can store to R8G8B8A8_SRGB images";
    }
    Graph g;
    ImageHandle lit = g.create_image({"lit", VK_FORMAT_R8G8B8A8_SRGB, extent});
    g.add_pass("shade", PassKind::compute, [&](PassBuilder& b) {
        lit = b.write(lit, Usage::storage_write_compute);
        b.set_side_effects();
    }, [](const PassContext&) {});
    try {
        ExecutableGraph executable(graph_device(), std::move(g));
        FAIL() << "the device cannot store to sRGB images, yet the graph was built";
    } catch (const GraphError& e) {
        EXPECT_EQ(e.problems(), std::vector<std::string>{"image 'lit' (R8G8B8A8_SRGB): the device cannot use this format "
                                                         "as a storage image (storage_write_compute in pass 'shade')"});
    }
    // TearDown checks that the layers saw nothing: no image was created.
}

}  // namespace
}  // namespace xilight::gpu_tests
