// The two-pass example of docs/rendergraph.md, compiled GPU-free against the
// installed package; exits 0 when its barrier plan is the documented one.
#include <xilight/graph/debug.hpp>
#include <xilight/graph/pass_context.hpp>
#include <xilight/graph/plan.hpp>

#include <iostream>
#include <string>

using namespace xilight::graph;

// --- docs/rendergraph.md: a first graph ---
CompiledPlan build_and_compile(Graph& graph) {
    ImageHandle scene = graph.create_image({"scene", VK_FORMAT_R16G16B16A16_SFLOAT, {1280, 720}});
    ImageHandle swapchain = graph.import_image({
        .desc = {"swapchain", VK_FORMAT_B8G8R8A8_SRGB, {1280, 720}},
        // The acquire semaphore is waited for at colour output; the image is
        // handed to vkQueuePresentKHR afterwards.
        .initial = {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED},
        .final = state_after(Usage::present)});
    graph.add_pass("draw", PassKind::graphics, [&](PassBuilder& pass) {
        scene = pass.color_attachment(scene, AttachmentOps::clear_color(0.0f, 0.0f, 0.0f, 1.0f));
    }, [](const PassContext& ctx) {
        vkCmdDraw(ctx.cmd, 3, 1, 0, 0);  // after binding a pipeline made for dynamic rendering
    });
    graph.add_pass("tonemap", PassKind::graphics, [&](PassBuilder& pass) {
        pass.read(scene, Usage::sampled_fragment);
        swapchain = pass.color_attachment(swapchain, {.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE});
    }, [](const PassContext& ctx) {
        vkCmdDraw(ctx.cmd, 3, 1, 0, 0);  // samples ctx.view(scene) through the engine's descriptor set
    });
    // Without a device, a memory oracle stands in for vkGetDeviceImageMemoryRequirements.
    CompileOptions options;
    options.memory = [](const ResourceDecl& r, VkImageUsageFlags, VkBufferUsageFlags) {
        return MemoryRequirements{VkDeviceSize{8} * r.image.extent.width * r.image.extent.height, 4096, ~0u};
    };
    return compile(graph, options);
}
// --- end of the example ---

int main() {
    Graph graph;
    const CompiledPlan plan = build_and_compile(graph);
    const std::string text = barrier_plan_text(graph, plan);
    std::cout << text;
    const std::string expected =
        "pass 'draw' (graphics)\n"
        "  image 'scene' UNDEFINED -> ATTACHMENT_OPTIMAL | src FRAGMENT_SHADER NONE"
        " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
        "pass 'tonemap' (graphics)\n"
        "  image 'scene' ATTACHMENT_OPTIMAL -> READ_ONLY_OPTIMAL | src COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE"
        " | dst FRAGMENT_SHADER SHADER_SAMPLED_READ\n"
        "  image 'swapchain' UNDEFINED -> ATTACHMENT_OPTIMAL | src COLOR_ATTACHMENT_OUTPUT NONE"
        " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
        "after the graph\n"
        "  image 'swapchain' ATTACHMENT_OPTIMAL -> PRESENT_SRC | src COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE"
        " | dst NONE NONE\n";
    if (text != expected) {
        std::cerr << "consumer: the barrier plan differs from the documented one:\n" << expected;
        return 1;
    }
    return 0;
}
