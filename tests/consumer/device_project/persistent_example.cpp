// The persistent-resource example of docs/rendergraph.md, run on a device of
// its own against the installed package: temporal accumulation through a
// persistent image and its history, which swap roles every frame.
#include "device.hpp"

#include <xilight/graph/debug.hpp>
#include <xilight/graph/graph.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "spirv/accumulate.comp.h"

using namespace xilight::graph;
using consumer::vk;

constexpr VkExtent2D extent{8, 8};

// --- docs/rendergraph.md: persistent example ---
// Every frame: result = mix(last frame's result, 1.0, 0.5), from zeros:
// 0.5, 0.75, 0.875, ... The frame's result is copied to `host` (host_read).
// `pipeline` is made once the graph has made the pass's set layout.
Graph accumulation_graph(VkSampler sampler, const consumer::HostBuffer& host, const consumer::Pipeline* const& pipeline) {
    Graph graph;
    ImageHandle result = graph.create_persistent_image({"result", VK_FORMAT_R32_SFLOAT, extent});
    const ImageHandle previous = graph.history(result);  // last frame's result; zeros in the first
    BufferHandle readback = graph.import_buffer(host.import("readback"));
    graph.add_pass("accumulate", PassKind::compute, [&](PassBuilder& pass) {
        pass.read(previous, Usage::sampled_compute, {.binding = 0, .sampler = sampler});
        result = pass.write(result, Usage::storage_write_compute, {.binding = 1});
    }, [&pipeline](const PassContext& ctx) {
        consumer::Params params;
        params.value = 1.0f;  // this frame's sample
        pipeline->bind(ctx.cmd, ctx.descriptor_set(), params);
        vk.vkCmdDispatch(ctx.cmd, 1, 1, 1);
    });
    graph.add_pass("copy_out", PassKind::transfer, [&](PassBuilder& pass) {
        pass.read(result, Usage::transfer_src);
        readback = pass.write(readback, Usage::transfer_dst);
    }, [result, readback](const PassContext& ctx) {
        const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                       .imageExtent = {extent.width, extent.height, 1}};
        vk.vkCmdCopyImageToBuffer(ctx.cmd, ctx.image(result), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                  ctx.buffer(readback), 1, &region);
    });
    return graph;
}
// --- end of the example ---

namespace {

const char* const documented_plan =
    "pass 'accumulate' (compute)\n"
    "  image 'result' tracked -> GENERAL | src tracked | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
    "  image 'result (history)' tracked -> READ_ONLY_OPTIMAL | src tracked | dst COMPUTE_SHADER SHADER_SAMPLED_READ\n"
    "pass 'copy_out' (transfer)\n"
    "  image 'result' GENERAL -> TRANSFER_SRC_OPTIMAL | src COMPUTE_SHADER SHADER_STORAGE_WRITE"
    " | dst ALL_TRANSFER TRANSFER_READ\n"
    "  buffer 'readback' | src HOST NONE | dst ALL_TRANSFER TRANSFER_WRITE\n"
    "after the graph\n"
    "  buffer 'readback' | src ALL_TRANSFER TRANSFER_WRITE | dst HOST HOST_READ\n";

bool check(consumer::Device& device) {
    consumer::HostBuffer host(device, extent.width * extent.height * sizeof(float));
    const consumer::Sampler sampler(device.device());
    const consumer::Pipeline* pipeline = nullptr;
    ExecutableGraph executable(device.graph_device(), accumulation_graph(sampler.get(), host, pipeline));
    const auto accumulate =
        consumer::Pipeline::compute(device.device(), accumulate_comp, executable.set_layout("accumulate"));
    pipeline = &accumulate;
    const std::string plan = barrier_plan_text(executable.graph(), executable.plan());
    std::printf("%s", plan.c_str());
    std::uint32_t wrong = 0;
    for (int frame = 1; frame <= 8; ++frame) {
        device.submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
        const float want = 1.0f - std::ldexp(1.0f, -frame);
        for (std::uint32_t i = 0; i < extent.width * extent.height; ++i) wrong += host.floats()[i] == want ? 0 : 1;
        std::printf("persistent_example: frame %d: %g (want %g)\n", frame, host.floats()[0], want);
    }
    if (plan != documented_plan) std::fprintf(stderr, "persistent_example: the plan differs from the documented one:\n%s", documented_plan);
    return wrong == 0 && plan == documented_plan;
}

}  // namespace

int main() { return consumer::run("persistent_example", check); }
