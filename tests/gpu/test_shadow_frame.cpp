// The thesis's frame shape (as tests/unit/graph/frame.hpp's shadow_shaped_graph) with real work:
// two depth-only shadow passes, the combine compute pass, the forward pass
// sampling its result, and a copy into an imported host buffer.
#include "support.hpp"

#include "xilight/graph/graph.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "test_spirv/combine.comp.h"
#include "test_spirv/forward.frag.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkExtent2D shadow_extent{64, 64};
constexpr VkExtent2D camera_extent{32, 32};  // smaller: the forward pass texel-fetches the shadow map
constexpr VkDeviceSize radiance_bytes = camera_extent.width * camera_extent.height * 4 * sizeof(float);
constexpr float back_depth = 0.25f;   // drawn by 'shadow_front_culled' into the back-face map
constexpr float front_depth = 0.75f;  // drawn by 'shadow_back_culled' into the front-face map
constexpr float camera_depth = 0.5f;
constexpr float shadow_value = back_depth + 4.0f * front_depth;  // combine.comp

// Builds and compiles the frame on construction; record with executable->record().
class ShadowFrame {
public:
    explicit ShadowFrame(const gpu::Context& context)
        : host(readback_buffer(context, radiance_bytes, "target")),
          depth_only(graphics_pipeline(context.device(), {.depth_format = VK_FORMAT_D32_SFLOAT})),
          combine(compute_pipeline(context.device(), combine_comp,
                                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                    VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE})),
          forward(graphics_pipeline(context.device(), {.fragment = forward_frag,
                                                       .color_formats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                                                       .depth_format = VK_FORMAT_D32_SFLOAT,
                                                       .bindings = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}})),
          descriptors(context.device()),
          combine_set(descriptors.allocate(combine)),
          forward_set(descriptors.allocate(forward)) {
        Graph g;
        ImageHandle back_faces = g.create_image({"shadow_back_faces", VK_FORMAT_D32_SFLOAT, shadow_extent});
        ImageHandle front_faces = g.create_image({"shadow_front_faces", VK_FORMAT_D32_SFLOAT, shadow_extent});
        ImageHandle shadow = g.create_image({"shadow_depth", VK_FORMAT_R32_SFLOAT, shadow_extent});
        ImageHandle radiance = g.create_image({"radiance", VK_FORMAT_R32G32B32A32_SFLOAT, camera_extent});
        ImageHandle depth = g.create_image({"camera_depth", VK_FORMAT_D32_SFLOAT, camera_extent});
        BufferHandle target = import_readback(g, host, "target");
        auto draw_at = [this](float z) {
            return [this, z](const PassContext& pass) {
                Params params;
                params.depth = z;
                bind(pass.cmd, depth_only, VK_NULL_HANDLE, params, pass.render_extent);
                draw_fullscreen(pass.cmd);
            };
        };
        g.add_pass("shadow_front_culled", PassKind::graphics,
                   [&](PassBuilder& b) { back_faces = b.depth_attachment(back_faces); }, draw_at(back_depth));
        g.add_pass("shadow_back_culled", PassKind::graphics,
                   [&](PassBuilder& b) { front_faces = b.depth_attachment(front_faces); }, draw_at(front_depth));
        g.add_pass("combine", PassKind::compute, [&](PassBuilder& b) {
            b.read(back_faces, Usage::sampled_compute);
            b.read(front_faces, Usage::sampled_compute);
            shadow = b.write(shadow, Usage::storage_write_compute);
        }, [this](const PassContext& pass) {
            bind(pass.cmd, combine, combine_set);
            dispatch_over(pass.cmd, shadow_extent);
        });
        g.add_pass("forward", PassKind::graphics, [&](PassBuilder& b) {
            b.read(shadow, Usage::sampled_fragment);
            radiance = b.color_attachment(radiance);
            depth = b.depth_attachment(depth);
        }, [this](const PassContext& pass) {
            Params params;
            params.depth = camera_depth;
            bind(pass.cmd, forward, forward_set, params, pass.render_extent);
            draw_fullscreen(pass.cmd);
        });
        g.add_pass("copy_out", PassKind::transfer, [&](PassBuilder& b) {
            b.read(radiance, Usage::transfer_src);
            target = b.write(target, Usage::transfer_dst);
        }, [radiance, target](const PassContext& pass) {
            copy_image_to_buffer(pass.cmd, pass.image(radiance), camera_extent, pass.buffer(target));
        });

        executable = std::make_unique<ExecutableGraph>(context.graph_device(), std::move(g));
        descriptors.sampled(combine_set, 0, executable->view(back_faces));
        descriptors.sampled(combine_set, 1, executable->view(front_faces));
        descriptors.storage_image(combine_set, 2, executable->view(shadow));
        descriptors.sampled(forward_set, 0, executable->view(shadow));
    }
    ShadowFrame(const ShadowFrame&) = delete;  // the record callbacks point at this object
    ShadowFrame& operator=(const ShadowFrame&) = delete;

    gpu::Buffer host;
    Pipeline depth_only;
    Pipeline combine;
    Pipeline forward;
    Descriptors descriptors;
    VkDescriptorSet combine_set;
    VkDescriptorSet forward_set;
    std::unique_ptr<ExecutableGraph> executable;
};

std::vector<std::string> scheduled_names(const ExecutableGraph& e) {
    std::vector<std::string> names;
    for (const ScheduledPass& p : e.plan().passes) names.push_back(e.graph().passes()[p.pass].name);
    return names;
}

TEST_F(GraphGpuTest, ShadowFrameRendersTheCombinedShadow) {
    ShadowFrame frame(context());
    const std::vector<std::string> order = {"shadow_front_culled", "shadow_back_culled", "combine", "forward",
                                            "copy_out"};
    EXPECT_EQ(scheduled_names(*frame.executable), order);
    context().submit_and_wait([&](VkCommandBuffer cmd) { frame.executable->record(cmd); });

    const std::vector<float> radiance = floats(frame.host);
    const std::uint32_t x = 5, y = 7;
    const float* pixel = &radiance[4 * (x + y * camera_extent.width)];
    EXPECT_FLOAT_EQ(pixel[0], shadow_value);
    EXPECT_FLOAT_EQ(pixel[1], 2.0f * shadow_value);
    EXPECT_FLOAT_EQ(pixel[2], camera_depth);
    EXPECT_FLOAT_EQ(pixel[3], 1.0f);
    std::uint32_t wrong = 0;  // every pixel is covered by the fullscreen triangle
    for (std::size_t i = 0; i < radiance.size(); i += 4) wrong += radiance[i] == pixel[0] ? 0 : 1;
    EXPECT_EQ(wrong, 0u);
}

TEST_F(GraphGpuTest, TimingsGiveEveryScheduledPassAFiniteDuration) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context().physical_device(), &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(context().physical_device(), &count, families.data());
    if (families[context().queue_family()].timestampValidBits == 0) {
        GTEST_SKIP() << context().device_name() << " has no timestamps on its queue";
    }

    ShadowFrame frame(context());
    context().submit_and_wait([&](VkCommandBuffer cmd) { frame.executable->record(cmd); });
    const std::vector<PassTiming> timings = frame.executable->timings();
    const std::vector<std::string> names = scheduled_names(*frame.executable);
    ASSERT_EQ(timings.size(), names.size());
    for (std::size_t i = 0; i < timings.size(); ++i) {
        std::cout << "  " << timings[i].pass << ": " << timings[i].milliseconds << " ms\n";
        EXPECT_EQ(timings[i].pass, names[i]);
        EXPECT_TRUE(std::isfinite(timings[i].milliseconds)) << timings[i].pass;
        EXPECT_GE(timings[i].milliseconds, 0.0) << timings[i].pass;
    }
}

}  // namespace
}  // namespace xilight::gpu_tests
