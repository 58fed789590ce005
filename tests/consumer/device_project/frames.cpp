// Issue 12's "done when" program: against the installed package, on its own
// instance and device, with no Vulkan symbol linked, under validation and
// synchronization validation, 100 frames with two in flight of a graph with
//   - a cube-map transient rendered face by face and sampled as a cube,
//   - a 3D persistent image updated every frame from its own previous version,
//   - an array image written layer by layer,
// every frame's results copied to the host and checked.
#include "device.hpp"

#include <xilight/graph/graph.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "spirv/add_coords_3d.comp.h"
#include "spirv/constant.frag.h"
#include "spirv/cube_faces.comp.h"
#include "spirv/fill_layer.comp.h"
#include "spirv/fullscreen.vert.h"

namespace {

using namespace xilight::graph;
using consumer::vk;

constexpr std::uint32_t frame_count = 100;
constexpr std::uint32_t in_flight = 2;
constexpr std::uint32_t side = 4;                   // the volume is side^3
constexpr VkExtent2D layer_extent{8, 8};
constexpr std::uint32_t layer_count = 4;
constexpr std::uint32_t layer_texels = layer_extent.width * layer_extent.height;
// Where copy_out puts each result in the frame's readback buffer (in floats).
constexpr std::uint32_t faces_at = 0, volume_at = 6 * 4, layers_at = volume_at + side * side * side * 4;
constexpr std::uint32_t readback_floats = layers_at + layer_count * layer_texels;

std::array<float, 4> face_colour(std::uint32_t face, std::uint64_t frame) {
    return {static_cast<float>(face + 1), static_cast<float>(frame), 10.0f * static_cast<float>(face), 1.0f};
}

// The values frame `frame` (0-based) must have left in `r`; the number wrong.
std::uint32_t wrong_values(const float* r, std::uint32_t frame) {
    std::uint32_t wrong = 0;
    for (std::uint32_t face = 0; face < 6; ++face) {
        const auto want = face_colour(face, frame);
        for (std::uint32_t c = 0; c < 4; ++c) wrong += r[faces_at + 4 * face + c] == want[c] ? 0 : 1;
    }
    const float n = static_cast<float>(frame + 1);  // add_coords_3d.comp ran n times on zeros
    for (std::uint32_t v = 0; v < side * side * side; ++v) {
        const float want[4] = {n * static_cast<float>(v % side), n * static_cast<float>(v / side % side),
                               n * static_cast<float>(v / (side * side)), n};
        for (std::uint32_t c = 0; c < 4; ++c) wrong += r[volume_at + 4 * v + c] == want[c] ? 0 : 1;
    }
    for (std::uint32_t layer = 0; layer < layer_count; ++layer) {
        for (std::uint32_t i = 0; i < layer_texels; ++i) {
            const float want = 100000.0f * static_cast<float>(layer) + static_cast<float>(frame) + static_cast<float>(i);
            wrong += r[layers_at + layer * layer_texels + i] == want ? 0 : 1;
        }
    }
    return wrong;
}

// One command buffer and one fence per frame in flight.
class Frames {
public:
    explicit Frames(const consumer::Device& device) : device_(device.device()), queue_(device.queue()) {
        const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                           .queueFamilyIndex = device.queue_family()};
        consumer::check(vk.vkCreateCommandPool(device_, &pool, nullptr, &pool_), "creating a command pool");
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = pool_,
                                                .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = in_flight};
        consumer::check(vk.vkAllocateCommandBuffers(device_, &alloc, cmds_.data()), "allocating command buffers");
        const VkFenceCreateInfo signalled{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO,
                                          .flags = VK_FENCE_CREATE_SIGNALED_BIT};
        for (VkFence& f : fences_) consumer::check(vk.vkCreateFence(device_, &signalled, nullptr, &f), "creating a fence");
    }
    ~Frames() {
        vk.vkWaitForFences(device_, in_flight, fences_.data(), VK_TRUE, UINT64_MAX);
        for (VkFence f : fences_) vk.vkDestroyFence(device_, f, nullptr);
        vk.vkDestroyCommandPool(device_, pool_, nullptr);
    }
    Frames(const Frames&) = delete;
    Frames& operator=(const Frames&) = delete;
    void wait(std::uint32_t slot) {
        consumer::check(vk.vkWaitForFences(device_, 1, &fences_[slot], VK_TRUE, UINT64_MAX), "waiting for a frame");
    }
    VkCommandBuffer begin(std::uint32_t slot) {
        consumer::check(vk.vkResetFences(device_, 1, &fences_[slot]), "resetting a fence");
        consumer::check(vk.vkResetCommandBuffer(cmds_[slot], 0), "resetting a command buffer");
        const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                             .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
        consumer::check(vk.vkBeginCommandBuffer(cmds_[slot], &begin), "beginning a frame");
        return cmds_[slot];
    }
    void submit(std::uint32_t slot) {
        consumer::check(vk.vkEndCommandBuffer(cmds_[slot]), "ending a frame");
        const VkCommandBufferSubmitInfo cmd{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                            .commandBuffer = cmds_[slot]};
        const VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                                   .commandBufferInfoCount = 1,
                                   .pCommandBufferInfos = &cmd};
        consumer::check(vk.vkQueueSubmit2(queue_, 1, &submit, fences_[slot]), "submitting a frame");
    }

private:
    VkDevice device_;
    VkQueue queue_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::array<VkCommandBuffer, in_flight> cmds_{};
    std::array<VkFence, in_flight> fences_{};
};

struct Pipelines {
    const consumer::Pipeline* face = nullptr;
    const consumer::Pipeline* sample = nullptr;
    const consumer::Pipeline* volume = nullptr;
    const consumer::Pipeline* layer = nullptr;
};

VkBufferImageCopy to_buffer(std::uint32_t at_float, VkExtent3D extent, std::uint32_t layers) {
    return {.bufferOffset = at_float * sizeof(float),
            .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers},
            .imageExtent = extent};
}

// The frame's graph. The pipelines are made once the graph has made the
// descriptor-set layouts of their passes, so the callbacks reach them through `p`.
Graph frame_graph(const Pipelines& p, VkSampler sampler, const consumer::HostBuffer& first_readback,
                  BufferHandle& readback) {
    Graph g;
    ImageHandle sky = g.create_image({.name = "sky", .format = VK_FORMAT_R32G32B32A32_SFLOAT, .extent = {8, 8},
                                      .array_layers = 6, .type = ImageType::cube});
    BufferHandle faces = g.create_buffer({"faces", 6 * 4 * sizeof(float)});
    ImageHandle volume = g.create_persistent_image({.name = "volume", .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                                                    .extent = {side, side}, .type = ImageType::image_3d,
                                                    .depth = side});
    ImageHandle layers = g.create_image({.name = "layers", .format = VK_FORMAT_R32_SFLOAT, .extent = layer_extent,
                                         .array_layers = layer_count});
    readback = g.import_buffer(first_readback.import("readback"));

    for (std::uint32_t face = 0; face < 6; ++face) {
        g.add_pass("sky_face_" + std::to_string(face), PassKind::graphics, [&, face](PassBuilder& b) {
            sky = b.color_attachment(sky, {.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE}, Subresources::layer(face));
        }, [&p, face](const PassContext& pass) {
            consumer::Params params;
            const auto colour = face_colour(face, pass.frame);
            std::copy(colour.begin(), colour.end(), params.color);
            p.face->bind(pass.cmd, VK_NULL_HANDLE, params, pass.render_extent);
            vk.vkCmdDraw(pass.cmd, 3, 1, 0, 0);
        });
    }
    g.add_pass("sample_sky", PassKind::compute, [&](PassBuilder& b) {
        b.read(sky, Usage::sampled_compute, {.binding = 0, .sampler = sampler});
        faces = b.write(faces, Usage::storage_write_compute, {.binding = 1});
    }, [&p](const PassContext& pass) {
        p.sample->bind(pass.cmd, pass.descriptor_set(), {});
        vk.vkCmdDispatch(pass.cmd, 1, 1, 1);
    });
    g.add_pass("update_volume", PassKind::compute, [&](PassBuilder& b) {
        volume = b.write(volume, Usage::storage_read_write_compute, {.binding = 0});
    }, [&p](const PassContext& pass) {
        p.volume->bind(pass.cmd, pass.descriptor_set(), {});
        vk.vkCmdDispatch(pass.cmd, 1, 1, 1);  // one 4x4x4 workgroup
    });
    for (std::uint32_t layer = 0; layer < layer_count; ++layer) {
        g.add_pass("layer_" + std::to_string(layer), PassKind::compute, [&, layer](PassBuilder& b) {
            layers = b.write(layers, Usage::storage_write_compute, {.range = Subresources::layer(layer), .binding = 0});
        }, [&p, layer](const PassContext& pass) {
            consumer::Params params;
            params.color[0] = static_cast<float>(pass.frame);
            params.value = 100.0f * static_cast<float>(layer);  // fill_layer.comp: 1000 * value
            p.layer->bind(pass.cmd, pass.descriptor_set(), params);
            vk.vkCmdDispatch(pass.cmd, 1, 1, 1);  // one 8x8 workgroup
        });
    }
    g.add_pass("copy_out", PassKind::transfer, [&](PassBuilder& b) {
        b.read(faces, Usage::transfer_src);
        b.read(volume, Usage::transfer_src);
        b.read(layers, Usage::transfer_src);
        readback = b.write(readback, Usage::transfer_dst);
    }, [=](const PassContext& pass) {
        const VkBufferCopy region{0, faces_at * sizeof(float), 6 * 4 * sizeof(float)};
        vk.vkCmdCopyBuffer(pass.cmd, pass.buffer(faces), pass.buffer(readback), 1, &region);
        const VkBufferImageCopy v = to_buffer(volume_at, {side, side, side}, 1);
        vk.vkCmdCopyImageToBuffer(pass.cmd, pass.image(volume), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                  pass.buffer(readback), 1, &v);
        const VkBufferImageCopy l = to_buffer(layers_at, {layer_extent.width, layer_extent.height, 1}, layer_count);
        vk.vkCmdCopyImageToBuffer(pass.cmd, pass.image(layers), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                  pass.buffer(readback), 1, &l);
    });
    return g;
}

bool run_frames(consumer::Device& device) {
    std::vector<consumer::HostBuffer> readbacks;
    for (std::uint32_t s = 0; s < in_flight; ++s) readbacks.emplace_back(device, readback_floats * sizeof(float));
    const consumer::Sampler sampler(device.device());
    Pipelines p;
    BufferHandle readback;
    ExecutableGraph executable(device.graph_device(), frame_graph(p, sampler.get(), readbacks[0], readback),
                               {.frames_in_flight = in_flight, .checked_access = true});
    const VkDevice d = device.device();
    const auto face = consumer::Pipeline::fullscreen(d, fullscreen_vert, constant_frag, VK_FORMAT_R32G32B32A32_SFLOAT);
    const auto sample = consumer::Pipeline::compute(d, cube_faces_comp, executable.set_layout("sample_sky"));
    const auto volume = consumer::Pipeline::compute(d, add_coords_3d_comp, executable.set_layout("update_volume"));
    const auto layer = consumer::Pipeline::compute(d, fill_layer_comp, executable.set_layout("layer_0"));
    p = {&face, &sample, &volume, &layer};

    std::uint32_t wrong = 0, checked = 0;
    {
        Frames frames(device);
        auto check_frame = [&](std::uint32_t frame) {
            const std::uint32_t w = wrong_values(readbacks[frame % in_flight].floats(), frame);
            if (w != 0) std::fprintf(stderr, "frames: frame %u has %u wrong values\n", frame, w);
            wrong += w;
            ++checked;
        };
        for (std::uint32_t frame = 0; frame < frame_count; ++frame) {
            const std::uint32_t slot = executable.next_slot();
            frames.wait(slot);  // frame - 2 has finished: check it, then reuse its set
            if (frame >= in_flight) check_frame(frame - in_flight);
            executable.rebind(readback, readbacks[slot].buffer());
            executable.record(frames.begin(slot));
            frames.submit(slot);
        }
        for (std::uint32_t frame = frame_count - in_flight; frame < frame_count; ++frame) {
            frames.wait(frame % in_flight);
            check_frame(frame);
        }
    }
    std::printf("frames: %u frames, %u checked, %u wrong values, %zu passes per frame\n", frame_count, checked, wrong,
                executable.plan().passes.size());
    return wrong == 0 && checked == frame_count && executable.plan().passes.size() == 13;
}

}  // namespace

int main() { return consumer::run("frames", run_frames); }
