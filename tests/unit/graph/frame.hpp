// Graphs the GPU-free tests of the graph library share, and small helpers.
// The renderer's real frame is tested in tests/unit/render/test_frame_plan.cpp.
#pragma once

#include "xilight/graph/graph.hpp"
#include "xilight/graph/plan.hpp"

namespace xilight::graph::testing {

inline void nothing(const PassContext&) {}

// Bytes per texel of the formats the tests use; enough for a fake device.
inline MemoryRequirements fake_memory(const ResourceDecl& r, VkImageUsageFlags, VkBufferUsageFlags) {
    if (!r.is_image) return {r.buffer.size, 256, ~0u};
    const VkDeviceSize texel = r.image.format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
    return {texel * r.image.extent.width * r.image.extent.height, 4096, ~0u};
}

inline CompileOptions fake_device(bool alias = true) { return {alias, fake_memory}; }

struct Frame {
    Graph graph;
    ImageHandle back_faces, front_faces, shadow, radiance, depth, target;
};

// A small graph shaped like the thesis's frame (not the renderer's, which has
// more uses per pass): two depth-only passes, a compute pass combining them,
// a graphics pass sampling the result, and a copy into an imported image.
inline Frame shadow_shaped_graph() {
    Frame f;
    Graph& g = f.graph;
    f.back_faces = g.create_image({"shadow_back_faces", VK_FORMAT_D32_SFLOAT, {1024, 1024}});
    f.front_faces = g.create_image({"shadow_front_faces", VK_FORMAT_D32_SFLOAT, {1024, 1024}});
    f.shadow = g.create_image({"shadow_depth", VK_FORMAT_R32_SFLOAT, {1024, 1024}});
    f.radiance = g.create_image({"radiance", VK_FORMAT_R32G32B32A32_SFLOAT, {800, 800}});
    f.depth = g.create_image({"camera_depth", VK_FORMAT_D32_SFLOAT, {800, 800}});
    f.target = g.import_image({.desc = {"target", VK_FORMAT_R32G32B32A32_SFLOAT, {800, 800}},
                               .initial = {},
                               .final = state_after(Usage::transfer_src)});
    g.add_pass("shadow_front_culled", PassKind::graphics,
               [&](PassBuilder& b) { f.back_faces = b.depth_attachment(f.back_faces); }, nothing);
    g.add_pass("shadow_back_culled", PassKind::graphics,
               [&](PassBuilder& b) { f.front_faces = b.depth_attachment(f.front_faces); }, nothing);
    g.add_pass("combine", PassKind::compute, [&](PassBuilder& b) {
        b.read(f.back_faces, Usage::sampled_compute);
        b.read(f.front_faces, Usage::sampled_compute);
        f.shadow = b.write(f.shadow, Usage::storage_write_compute);
    }, nothing);
    g.add_pass("forward", PassKind::graphics, [&](PassBuilder& b) {
        b.read(f.shadow, Usage::sampled_fragment);
        f.radiance = b.color_attachment(f.radiance);
        f.depth = b.depth_attachment(f.depth);
    }, nothing);
    g.add_pass("copy_out", PassKind::transfer, [&](PassBuilder& b) {
        b.read(f.radiance, Usage::transfer_src);
        f.target = b.write(f.target, Usage::transfer_dst);
    }, nothing);
    return f;
}

inline const char* kind_word(PassKind kind) {
    return kind == PassKind::graphics ? "graphics" : kind == PassKind::compute ? "compute" : "transfer";
}

// Whether validate() lets a pass of `kind` declare `usage` (of an image when
// the usage has an image flag, else of a buffer).
inline bool usage_allowed(Usage usage, PassKind kind) {
    const UsageInfo& info = usage_info(usage);
    Graph g;
    const bool image = info.image_usage != 0;
    const VkFormat format = usage == Usage::depth_attachment || usage == Usage::depth_read ? VK_FORMAT_D32_SFLOAT
                                                                                           : VK_FORMAT_R32_SFLOAT;
    const ImageHandle img = g.import_image({.desc = {"img", format, {8, 8}}});
    const BufferHandle buf = g.import_buffer({.desc = {"buf", 256}});
    g.add_pass("p", kind, [&](PassBuilder& b) {
        if (image) b.write(img, usage);  // write() declares reads as well
        else b.write(buf, usage);
    }, nothing);
    const std::string refusal = "pass 'p': " + std::string(info.name) + " of " + (image ? "image 'img'" : "buffer 'buf'") +
                                " is not allowed in a " + kind_word(kind) + " pass";
    for (const std::string& problem : validate(g))
        if (problem == refusal) return false;
    return true;
}

inline std::vector<std::string> pass_names(const Graph& g, const CompiledPlan& plan) {
    std::vector<std::string> names;
    for (const ScheduledPass& p : plan.passes) names.push_back(g.passes()[p.pass].name);
    return names;
}

}  // namespace xilight::graph::testing
