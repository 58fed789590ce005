// Image types on a device: a cube map rendered face by face and then sampled
// as a cube, a 2D array written layer by layer, and a multisampled colour
// attachment resolved into a single-sampled image. Per-layer barriers and
// per-part views come from the graph.
#include "support.hpp"

#include "xilight/graph/graph.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <set>
#include <vector>

#include "test_spirv/constant.frag.h"
#include "test_spirv/cube_faces.comp.h"
#include "test_spirv/fill_layer.comp.h"

namespace xilight::gpu_tests {
namespace {

using namespace xilight::graph;

constexpr VkFormat rgba32f = VK_FORMAT_R32G32B32A32_SFLOAT;

// The colour face f is drawn with: distinct in every channel.
std::array<float, 4> face_colour(std::uint32_t f) {
    const float n = static_cast<float>(f + 1);
    return {n, 10.0f * n, 100.0f * n, 1.0f};
}

TEST_F(GraphGpuTest, ACubeMapRenderedFaceByFaceIsSampledAsACube) {
    constexpr VkDeviceSize bytes = 6 * 4 * sizeof(float);
    gpu::Buffer host = readback_buffer(context(), bytes, "readback");
    const auto sampler = nearest_sampler(device());
    const Pipeline draw = graphics_pipeline(device(), {.fragment = constant_frag, .color_formats = {rgba32f}});
    const Pipeline* sample = nullptr;

    Graph g;
    ImageHandle cube = g.create_image({.name = "cube", .format = rgba32f, .extent = {8, 8}, .array_layers = 6,
                                       .type = ImageType::cube});
    BufferHandle values = g.create_buffer({"values", bytes});
    BufferHandle readback = import_readback(g, host, "readback");
    for (std::uint32_t face = 0; face < 6; ++face) {
        // One graphics pass per face, each rendering into one layer.
        g.add_pass("face_" + std::to_string(face), PassKind::graphics, [&, face](PassBuilder& b) {
            cube = b.color_attachment(cube, {.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE}, Subresources::layer(face));
        }, [&, face](const PassContext& pass) {
            Params params;
            std::memcpy(params.color, face_colour(face).data(), sizeof(params.color));
            bind(pass.cmd, draw, VK_NULL_HANDLE, params, pass.render_extent);
            draw_fullscreen(pass.cmd);
        });
    }
    g.add_pass("sample_faces", PassKind::compute, [&](PassBuilder& b) {
        b.read(cube, Usage::sampled_compute, {.binding = 0, .sampler = sampler.get()});
        values = b.write(values, Usage::storage_write_compute, {.binding = 1});
    }, [&](const PassContext& pass) {
        bind(pass.cmd, *sample, pass.descriptor_set());
        vkCmdDispatch(pass.cmd, 1, 1, 1);
    });
    add_copy_out(g, values, readback, bytes);

    ExecutableGraph executable(graph_device(), std::move(g));
    const Pipeline pipeline = compute_pipeline(device(), cube_faces_comp, executable.set_layout("sample_faces"));
    sample = &pipeline;
    EXPECT_TRUE(executable.plan().culled.empty()) << "each face keeps the faces before it";
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    const std::vector<float> result = floats(host);
    for (std::uint32_t face = 0; face < 6; ++face) {
        const auto want = face_colour(face);
        for (std::uint32_t c = 0; c < 4; ++c) EXPECT_EQ(result[4 * face + c], want[c]) << "face " << face << " channel " << c;
    }
}

TEST_F(GraphGpuTest, AnArrayImageIsWrittenLayerByLayerAndCopiedOutWhole) {
    constexpr VkExtent2D extent{8, 4};
    constexpr std::uint32_t layers = 4;
    constexpr std::uint32_t texels = extent.width * extent.height;
    gpu::Buffer host = readback_buffer(context(), layers * texels * sizeof(float), "readback");
    const Pipeline* fill = nullptr;

    Graph g;
    ImageHandle arr = g.create_image({.name = "layers", .format = VK_FORMAT_R32_SFLOAT, .extent = extent,
                                      .array_layers = layers});
    ImageHandle unused = g.create_image({"unused", VK_FORMAT_R32_SFLOAT, extent});
    BufferHandle readback = import_readback(g, host, "readback");
    for (std::uint32_t layer = 0; layer < layers; ++layer) {
        g.add_pass("layer_" + std::to_string(layer), PassKind::compute, [&, layer](PassBuilder& b) {
            // The binding gets a 2D view of this layer only.
            arr = b.write(arr, Usage::storage_write_compute, {.range = Subresources::layer(layer), .binding = 0});
        }, [&, layer](const PassContext& pass) {
            Params params;
            params.depth = static_cast<float>(layer);
            bind(pass.cmd, *fill, pass.descriptor_set(), params);
            dispatch_over(pass.cmd, extent);
        });
    }
    g.add_pass("nobody_reads_this", PassKind::compute,
               [&](PassBuilder& b) { unused = b.write(unused, Usage::storage_write_compute); },
               [](const PassContext&) { ADD_FAILURE() << "a culled pass was recorded"; });
    add_copy_out(g, arr, readback, extent, layers);

    ExecutableGraph executable(graph_device(), std::move(g));
    // Every layer has a view of its own, and none is the view of the whole array.
    std::set<VkImageView> views = {executable.view(arr)};
    for (std::uint32_t layer = 0; layer < layers; ++layer) views.insert(executable.view(arr, Subresources::layer(layer)));
    EXPECT_EQ(views.size(), layers + 1);
    EXPECT_EQ(views.count(VK_NULL_HANDLE), 0u);
    // A transient only culled passes use is never created: it has no image and no view.
    EXPECT_EQ(executable.image(unused), VK_NULL_HANDLE);
    EXPECT_EQ(executable.view(unused), VK_NULL_HANDLE);

    // The layers' passes declare the same bindings, so they share one layout and one pipeline.
    for (std::uint32_t layer = 1; layer < layers; ++layer) {
        EXPECT_EQ(executable.set_layout("layer_" + std::to_string(layer)), executable.set_layout("layer_0"));
    }
    EXPECT_NE(executable.set_layout("layer_0"), VK_NULL_HANDLE);
    const Pipeline pipeline = compute_pipeline(device(), fill_layer_comp, executable.set_layout("layer_0"));
    fill = &pipeline;
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    const std::vector<float> result = floats(host);
    std::uint32_t wrong = 0;
    for (std::uint32_t layer = 0; layer < layers; ++layer)
        for (std::uint32_t i = 0; i < texels; ++i)
            wrong += result[layer * texels + i] == 1000.0f * static_cast<float>(layer) + static_cast<float>(i) ? 0 : 1;
    EXPECT_EQ(wrong, 0u) << "layer 1 starts with " << result[texels] << ", layer 3 with " << result[3 * texels];
}

TEST_F(GraphGpuTest, AMultisampledColourAttachmentIsResolvedIntoATransient) {
    constexpr VkExtent2D extent{16, 16};
    constexpr VkFormat rgba8 = VK_FORMAT_R8G8B8A8_UNORM;
    constexpr std::uint32_t texels = extent.width * extent.height;
    gpu::Buffer host = readback_buffer(context(), texels * 4, "readback");
    const Pipeline draw = graphics_pipeline(
        device(), {.fragment = constant_frag, .color_formats = {rgba8}, .samples = VK_SAMPLE_COUNT_4_BIT});

    Graph g;
    ImageHandle msaa = g.create_image({.name = "msaa", .format = rgba8, .extent = extent, .samples = VK_SAMPLE_COUNT_4_BIT});
    ImageHandle resolved = g.create_image({"resolved", rgba8, extent});
    BufferHandle readback = import_readback(g, host, "readback");
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        // The samples are not needed after the resolve.
        msaa = b.color_attachment(msaa, {.load = VK_ATTACHMENT_LOAD_OP_CLEAR, .store = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                         .clear = {.color = {{1.0f, 0.0f, 0.0f, 1.0f}}}});
        resolved = b.resolve_attachment(resolved, msaa);
    }, [&](const PassContext& pass) {
        Params params;
        params.color[1] = 1.0f;  // green over the red clear
        bind(pass.cmd, draw, VK_NULL_HANDLE, params, pass.render_extent);
        draw_fullscreen(pass.cmd);
    });
    add_copy_out(g, resolved, readback, extent);

    ExecutableGraph executable(graph_device(), std::move(g));
    context().submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    std::vector<std::uint8_t> bytes(texels * 4);
    std::memcpy(bytes.data(), host.mapped(), bytes.size());
    std::uint32_t wrong = 0;
    for (std::uint32_t i = 0; i < texels; ++i) {
        wrong += bytes[4 * i] == 0 && bytes[4 * i + 1] == 255 && bytes[4 * i + 2] == 0 && bytes[4 * i + 3] == 255 ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0u) << "texel 0 is " << int(bytes[0]) << ", " << int(bytes[1]) << ", " << int(bytes[2]) << ", "
                         << int(bytes[3]);
}

}  // namespace
}  // namespace xilight::gpu_tests
