// The compute example of docs/rendergraph.md, run on a device of its own
// against the installed package: two compute passes through graph-made
// descriptor sets and a copy to the host. Exits 0 when every square is right,
// the plan is the documented one and the validation layers said nothing.
#include "device.hpp"

#include <xilight/graph/debug.hpp>
#include <xilight/graph/graph.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "spirv/generate.comp.h"
#include "spirv/square.comp.h"

using namespace xilight::graph;
using consumer::vk;

// --- docs/rendergraph.md: compute example ---
std::vector<float> squares(consumer::Device& device, std::uint32_t n, std::string& plan) {
    consumer::HostBuffer host(device, n * sizeof(float));  // the engine's, host-visible
    const consumer::Pipeline* generate = nullptr;           // made from the graph's layouts below
    const consumer::Pipeline* square = nullptr;

    Graph graph;
    BufferHandle numbers = graph.create_buffer({"numbers", n * sizeof(float)});
    BufferHandle squared = graph.create_buffer({"squared", n * sizeof(float)});
    BufferHandle readback = graph.import_buffer(host.import("readback"));  // initial and final: host_read
    graph.add_pass("generate", PassKind::compute, [&](PassBuilder& pass) {
        numbers = pass.write(numbers, Usage::storage_write_compute, {.binding = 0});
    }, [&](const PassContext& ctx) {
        generate->bind(ctx.cmd, ctx.descriptor_set(), {});  // set 0 = the graph's set for this pass
        vk.vkCmdDispatch(ctx.cmd, n / 64, 1, 1);
    });
    graph.add_pass("square", PassKind::compute, [&](PassBuilder& pass) {
        pass.read(numbers, Usage::storage_read_compute, {.binding = 0});
        squared = pass.write(squared, Usage::storage_write_compute, {.binding = 1});
    }, [&](const PassContext& ctx) {
        square->bind(ctx.cmd, ctx.descriptor_set(), {});
        vk.vkCmdDispatch(ctx.cmd, n / 64, 1, 1);
    });
    graph.add_pass("copy_out", PassKind::transfer, [&](PassBuilder& pass) {
        pass.read(squared, Usage::transfer_src);
        readback = pass.write(readback, Usage::transfer_dst);
    }, [&](const PassContext& ctx) {
        const VkBufferCopy region{0, 0, n * sizeof(float)};
        vk.vkCmdCopyBuffer(ctx.cmd, ctx.buffer(squared), ctx.buffer(readback), 1, &region);
    });

    ExecutableGraph executable(device.graph_device(), std::move(graph));
    // One descriptor-set layout per pass with bindings, types and stages from the usages.
    const auto generate_pipeline =
        consumer::Pipeline::compute(device.device(), generate_comp, executable.set_layout("generate"));
    const auto square_pipeline = consumer::Pipeline::compute(device.device(), square_comp, executable.set_layout("square"));
    generate = &generate_pipeline;
    square = &square_pipeline;
    device.submit_and_wait([&](VkCommandBuffer cmd) { executable.record(cmd); });
    plan = barrier_plan_text(executable.graph(), executable.plan());
    return {host.floats(), host.floats() + n};
}
// --- end of the example ---

namespace {

const char* const documented_plan =
    "pass 'generate' (compute)\n"
    "  buffer 'numbers' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
    "pass 'square' (compute)\n"
    "  buffer 'numbers' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_READ\n"
    "  buffer 'squared' | src COMPUTE_SHADER|ALL_TRANSFER SHADER_STORAGE_WRITE | dst COMPUTE_SHADER SHADER_STORAGE_WRITE\n"
    "pass 'copy_out' (transfer)\n"
    "  buffer 'squared' | src COMPUTE_SHADER SHADER_STORAGE_WRITE | dst ALL_TRANSFER TRANSFER_READ\n"
    "  buffer 'readback' | src HOST NONE | dst ALL_TRANSFER TRANSFER_WRITE\n"
    "after the graph\n"
    "  buffer 'readback' | src ALL_TRANSFER TRANSFER_WRITE | dst HOST HOST_READ\n";

bool check(consumer::Device& device) {
    constexpr std::uint32_t n = 256;
    std::string plan;
    const std::vector<float> result = squares(device, n, plan);
    std::uint32_t wrong = 0;
    for (std::uint32_t i = 0; i < n; ++i) wrong += result[i] == static_cast<float>(i * i) ? 0 : 1;
    std::printf("compute_example: %u of %u squares wrong\n%s", wrong, n, plan.c_str());
    if (plan != documented_plan) std::fprintf(stderr, "compute_example: the plan differs from the documented one:\n%s", documented_plan);
    return wrong == 0 && plan == documented_plan;
}

}  // namespace

int main() { return consumer::run("compute_example", check); }
