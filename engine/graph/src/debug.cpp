#include "xilight/graph/debug.hpp"

#include <set>
#include <sstream>
#include <utility>

namespace xilight::graph {
namespace {

template <typename Flags>
std::string flag_names(Flags flags, std::initializer_list<std::pair<Flags, const char*>> names) {
    if (flags == 0) return "NONE";
    std::string text;
    for (const auto& [bit, name] : names) {
        if ((flags & bit) == 0) continue;
        text += (text.empty() ? "" : "|") + std::string(name);
        flags &= ~bit;
    }
    if (flags != 0) text += (text.empty() ? "" : "|") + std::to_string(static_cast<unsigned long long>(flags));
    return text;
}

const char* kind_name(PassKind kind) {
    switch (kind) {
    case PassKind::graphics: return "graphics";
    case PassKind::compute: return "compute";
    case PassKind::transfer: return "transfer";
    }
    return "?";
}

std::string range_text(const ResourceDecl& res, const VkImageSubresourceRange& r) {
    if (r.baseMipLevel == 0 && r.levelCount == res.image.mip_levels && r.baseArrayLayer == 0 &&
        r.layerCount == layer_count(res.image)) {
        return "";
    }
    auto span = [](const char* what, std::uint32_t base, std::uint32_t count) {
        return std::string(what) + (count == 1 ? " " + std::to_string(base)
                                               : "s " + std::to_string(base) + "-" + std::to_string(base + count - 1));
    };
    std::string text = " [";
    if (r.baseMipLevel != 0 || r.levelCount != res.image.mip_levels) text += span("mip", r.baseMipLevel, r.levelCount);
    if (r.baseArrayLayer != 0 || r.layerCount != layer_count(res.image)) {
        text += (text.size() > 2 ? ", " : "") + span("layer", r.baseArrayLayer, r.layerCount);
    }
    return text + "]";
}

std::string barrier_line(const Graph& graph, std::uint32_t resource, const ResourceState& src,
                         const ResourceState& dst, bool is_image, bool tracked, const VkImageSubresourceRange* range) {
    const ResourceDecl& res = graph.resources()[resource];
    std::string line = std::string(is_image ? "image '" : "buffer '") + res.name() + "'";
    if (range) line += range_text(res, *range);
    if (tracked) {
        if (is_image) line += " tracked -> " + layout_name(dst.layout);
        line += " | src tracked";
    } else {
        if (is_image) line += " " + layout_name(src.layout) + " -> " + layout_name(dst.layout);
        line += " | src " + stage_names(src.stages) + " " + access_names(src.access);
    }
    line += " | dst " + stage_names(dst.stages) + " " + access_names(dst.access);
    return line;
}

void write_batch(std::ostringstream& out, const Graph& graph, const BarrierBatch& batch) {
    for (const ImageBarrier& b : batch.images) {
        out << "  " << barrier_line(graph, b.resource, b.src, b.dst, true, b.src_tracked, &b.range) << "\n";
    }
    for (const BufferBarrier& b : batch.buffers) {
        out << "  " << barrier_line(graph, b.resource, b.src, b.dst, false, b.src_tracked, nullptr) << "\n";
    }
}

const char* lifetime_label(const ResourceDecl& res) {
    switch (res.lifetime) {
    case Lifetime::imported: return "\\n(imported)";
    case Lifetime::persistent: return "\\n(persistent)";
    case Lifetime::history: return "\\n(previous execution)";
    case Lifetime::transient: return "";
    }
    return "";
}

std::string escape(const std::string& text) {
    std::string out;
    for (char c : text) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out;
}

}  // namespace

std::string stage_names(VkPipelineStageFlags2 stages) {
    return flag_names<VkPipelineStageFlags2>(
        // Every stage a named or custom usage can name, so that no plan shows a bare number.
        stages, {{VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, "TOP_OF_PIPE"},
                 {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, "DRAW_INDIRECT"},
                 {VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT, "VERTEX_INPUT"},
                 {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, "INDEX_INPUT"},
                 {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, "VERTEX_ATTRIBUTE_INPUT"},
                 {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, "VERTEX_SHADER"},
                 {VK_PIPELINE_STAGE_2_PRE_RASTERIZATION_SHADERS_BIT, "PRE_RASTERIZATION_SHADERS"},
                 {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, "EARLY_FRAGMENT_TESTS"},
                 {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, "FRAGMENT_SHADER"},
                 {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, "LATE_FRAGMENT_TESTS"},
                 {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, "COLOR_ATTACHMENT_OUTPUT"},
                 {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, "COMPUTE_SHADER"},
                 {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, "ALL_TRANSFER"},
                 {VK_PIPELINE_STAGE_2_COPY_BIT, "COPY"},
                 {VK_PIPELINE_STAGE_2_BLIT_BIT, "BLIT"},
                 {VK_PIPELINE_STAGE_2_RESOLVE_BIT, "RESOLVE"},
                 {VK_PIPELINE_STAGE_2_CLEAR_BIT, "CLEAR"},
                 {VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, "BOTTOM_OF_PIPE"},
                 {VK_PIPELINE_STAGE_2_HOST_BIT, "HOST"},
                 {VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, "ALL_GRAPHICS"},
                 {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, "ALL_COMMANDS"}});
}

std::string access_names(VkAccessFlags2 access) {
    return flag_names<VkAccessFlags2>(
        access, {{VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, "INDIRECT_COMMAND_READ"},
                 {VK_ACCESS_2_INDEX_READ_BIT, "INDEX_READ"},
                 {VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, "VERTEX_ATTRIBUTE_READ"},
                 {VK_ACCESS_2_UNIFORM_READ_BIT, "UNIFORM_READ"},
                 {VK_ACCESS_2_INPUT_ATTACHMENT_READ_BIT, "INPUT_ATTACHMENT_READ"},
                 {VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, "SHADER_SAMPLED_READ"},
                 {VK_ACCESS_2_SHADER_STORAGE_READ_BIT, "SHADER_STORAGE_READ"},
                 {VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, "SHADER_STORAGE_WRITE"},
                 {VK_ACCESS_2_SHADER_READ_BIT, "SHADER_READ"},
                 {VK_ACCESS_2_SHADER_WRITE_BIT, "SHADER_WRITE"},
                 {VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, "COLOR_ATTACHMENT_READ"},
                 {VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, "COLOR_ATTACHMENT_WRITE"},
                 {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, "DEPTH_STENCIL_ATTACHMENT_READ"},
                 {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, "DEPTH_STENCIL_ATTACHMENT_WRITE"},
                 {VK_ACCESS_2_TRANSFER_READ_BIT, "TRANSFER_READ"},
                 {VK_ACCESS_2_TRANSFER_WRITE_BIT, "TRANSFER_WRITE"},
                 {VK_ACCESS_2_HOST_READ_BIT, "HOST_READ"},
                 {VK_ACCESS_2_HOST_WRITE_BIT, "HOST_WRITE"},
                 {VK_ACCESS_2_MEMORY_READ_BIT, "MEMORY_READ"},
                 {VK_ACCESS_2_MEMORY_WRITE_BIT, "MEMORY_WRITE"}});
}

std::string layout_name(VkImageLayout layout) {
    switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED: return "UNDEFINED";
    case VK_IMAGE_LAYOUT_GENERAL: return "GENERAL";
    case VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL: return "ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL: return "READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL: return "SHADER_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL: return "TRANSFER_SRC_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL: return "TRANSFER_DST_OPTIMAL";
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR: return "PRESENT_SRC";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL: return "COLOR_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL: return "DEPTH_STENCIL_ATTACHMENT_OPTIMAL";
    default: return "layout " + std::to_string(static_cast<int>(layout));
    }
}

std::string format_name(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8_UNORM: return "R8_UNORM";
    case VK_FORMAT_R8G8B8A8_UNORM: return "R8G8B8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_SRGB: return "R8G8B8A8_SRGB";
    case VK_FORMAT_B8G8R8A8_UNORM: return "B8G8R8A8_UNORM";
    case VK_FORMAT_B8G8R8A8_SRGB: return "B8G8R8A8_SRGB";
    case VK_FORMAT_R16G16B16A16_SFLOAT: return "R16G16B16A16_SFLOAT";
    case VK_FORMAT_R32_SFLOAT: return "R32_SFLOAT";
    case VK_FORMAT_R32G32_SFLOAT: return "R32G32_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "R32G32B32A32_SFLOAT";
    case VK_FORMAT_R32_UINT: return "R32_UINT";
    case VK_FORMAT_D16_UNORM: return "D16_UNORM";
    case VK_FORMAT_D32_SFLOAT: return "D32_SFLOAT";
    case VK_FORMAT_D24_UNORM_S8_UINT: return "D24_UNORM_S8_UINT";
    case VK_FORMAT_BC1_RGB_UNORM_BLOCK: return "BC1_RGB_UNORM_BLOCK";
    default: return "VkFormat " + std::to_string(static_cast<int>(format));
    }
}

std::string barrier_plan_text(const Graph& graph, const CompiledPlan& plan) {
    std::ostringstream out;
    for (const ScheduledPass& scheduled : plan.passes) {
        const PassDecl& pass = graph.passes()[scheduled.pass];
        out << "pass '" << pass.name << "' (" << kind_name(pass.kind) << (pass.conditional ? ", conditional" : "") << ")\n";
        write_batch(out, graph, scheduled.before);
    }
    if (!plan.final_barriers.empty()) {
        out << "after the graph\n";
        write_batch(out, graph, plan.final_barriers);
    }
    for (const CulledPass& culled : plan.culled) {
        out << "culled '" << graph.passes()[culled.pass].name << "': " << culled.reason << "\n";
    }
    return out.str();
}

std::string to_dot(const Graph& graph, const CompiledPlan& plan) {
    std::ostringstream out;
    out << "digraph xilight {\n  rankdir=LR;\n  node [fontname=\"sans-serif\"];\n";
    std::vector<int> position(graph.passes().size(), -1);
    for (std::size_t i = 0; i < plan.passes.size(); ++i) position[plan.passes[i].pass] = static_cast<int>(i);
    for (std::uint32_t p = 0; p < graph.passes().size(); ++p) {
        const PassDecl& pass = graph.passes()[p];
        out << "  p" << p << " [shape=box, style=\"rounded,filled\", fillcolor=\""
            << (position[p] < 0 ? "gray85" : "lightblue") << "\", label=\"" << escape(pass.name)
            << (position[p] < 0 ? "\\n(culled)" : "\\n#" + std::to_string(position[p])) << "\"];\n";
    }
    // Resource versions, named r<resource>v<version>; a transient's initial
    // contents appear only if some pass reads them.
    std::set<std::pair<std::uint32_t, std::uint32_t>> shown;
    for (const PassDecl& pass : graph.passes()) {
        for (const Use& use : pass.uses) {
            if (use.reads_previous()) shown.insert({use.resource, use.version});
            if (use.produces != invalid_index) shown.insert({use.resource, use.produces});
        }
    }
    for (std::uint32_t r = 0; r < graph.resources().size(); ++r) {
        const ResourceDecl& res = graph.resources()[r];
        if (res.has_initial_contents()) shown.insert({r, 0});
        for (std::uint32_t v = 0; v < res.versions; ++v) {
            if (!shown.count({r, v})) continue;
            out << "  r" << r << "v" << v << " [shape=ellipse, label=\"" << escape(res.name()) << " v" << v
                << lifetime_label(res) << (res.exported ? "\\n(exported)" : "") << "\"];\n";
        }
    }
    for (std::uint32_t p = 0; p < graph.passes().size(); ++p) {
        BarrierBatch none;
        const BarrierBatch& batch = position[p] < 0 ? none : plan.passes[position[p]].before;
        for (const Use& use : graph.passes()[p].uses) {
            std::string label(use.info().name);
            for (const ImageBarrier& b : batch.images) {
                if (b.resource != use.resource) continue;
                label += "\\n" + (b.src_tracked ? std::string("tracked") : layout_name(b.src.layout)) + " -> " +
                         layout_name(b.dst.layout);
            }
            if (!use.reads_previous() && use.produces != invalid_index) {
                out << "  p" << p << " -> r" << use.resource << "v" << use.produces << " [label=\"" << label << "\"];\n";
                continue;
            }
            out << "  r" << use.resource << "v" << use.version << " -> p" << p << " [label=\"" << label << "\"];\n";
            if (use.produces != invalid_index) out << "  p" << p << " -> r" << use.resource << "v" << use.produces << ";\n";
        }
    }
    out << "}\n";
    return out.str();
}

}  // namespace xilight::graph
