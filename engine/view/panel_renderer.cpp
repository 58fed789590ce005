#include "view/panel_renderer.hpp"

#include "gpu/layouts.hpp"
#include "spirv/panel_frag.h"
#include "spirv/panel_vert.h"
#include "view/screen_pipeline.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

namespace xilight::view {
namespace {

using gpu::check;

// The atlas as panel.frag reads it: a header, then the coverage bytes.
std::vector<std::uint32_t> atlas_words() {
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&pixels, &width, &height);
    const std::size_t count = std::size_t(width) * height;
    std::vector<std::uint32_t> words(2 + (count + 3) / 4, 0u);
    words[0] = std::uint32_t(width);
    words[1] = std::uint32_t(height);
    std::memcpy(words.data() + 2, pixels, count);  // little-endian: texel i is byte i % 4 of word i / 4
    return words;
}

struct Transform {
    float scale[2];
    float offset[2];
};

}  // namespace

PanelRenderer::PanelRenderer(const gpu::Context& context, VkFormat target_format, bool target_is_srgb)
    : context_(context) {
    const VkDevice device = context.device();
    try {
        const std::vector<std::uint32_t> words = atlas_words();
        atlas_.emplace(context, words.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "panel font");
        atlas_->upload(std::span<const std::uint32_t>(words));
        ImGui::GetIO().Fonts->SetTexID(reinterpret_cast<ImTextureID>(atlas_->handle()));

        // The layout of the set the graph makes from add()'s storage_read_fragment use of the atlas.
        set_layout_ = gpu::create_set_layout(device, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, VK_SHADER_STAGE_FRAGMENT_BIT, "panel");
        layout_ = gpu::create_pipeline_layout(device, set_layout_, VK_SHADER_STAGE_VERTEX_BIT, sizeof(Transform), "panel");
        pipeline_ = make_screen_pipeline(
            device, {.layout = layout_,
                     .vertex = panel_vert,
                     .fragment = panel_frag,
                     .color_format = target_format,
                     .fragment_constant = target_is_srgb ? VK_TRUE : VK_FALSE,
                     .bindings = {{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX}},
                     .attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)},
                                    {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)},
                                    {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)}},
                     .alpha_blend = true});
    } catch (...) {
        release();
        throw;
    }
}

PanelRenderer::~PanelRenderer() { release(); }

void PanelRenderer::release() {
    const VkDevice device = context_.device();
    if (pipeline_) vkDestroyPipeline(device, pipeline_, nullptr);
    if (layout_) vkDestroyPipelineLayout(device, layout_, nullptr);
    if (set_layout_) vkDestroyDescriptorSetLayout(device, set_layout_, nullptr);
    pipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    set_layout_ = VK_NULL_HANDLE;
}

graph::ImageHandle PanelRenderer::add(graph::Graph& g, graph::ImageHandle target) {
    using graph::HostAccess;
    using graph::Usage;
    const graph::BufferHandle vertices =
        g.create_buffer({"panel_vertices", max_vertices * sizeof(ImDrawVert), HostAccess::write});
    const graph::BufferHandle indices = g.create_buffer({"panel_indices", max_indices * sizeof(ImDrawIdx), HostAccess::write});
    const graph::BufferHandle atlas = g.import_buffer({.desc = {"panel_font", atlas_->size()}, .buffer = atlas_->handle()});
    g.add_pass("panel", graph::PassKind::graphics,
               [&](graph::PassBuilder& b) {
                   b.read(vertices, Usage::vertex_input);
                   b.read(indices, Usage::vertex_input);
                   b.read(atlas, Usage::storage_read_fragment, {.binding = 0});
                   target = b.color_attachment(target, graph::AttachmentOps::keep());
               },
               [this, vertices, indices](const graph::PassContext& pass) { draw(pass, vertices, indices); });
    return target;
}

void PanelRenderer::draw(const graph::PassContext& pass, graph::BufferHandle vertex_buffer,
                         graph::BufferHandle index_buffer) {
    const ImDrawData* data = ImGui::GetDrawData();
    if (!data || data->TotalVtxCount == 0) return;
    if (std::size_t(data->TotalVtxCount) > max_vertices || std::size_t(data->TotalIdxCount) > max_indices) {
        if (!told_of_overflow_) std::fprintf(stderr, "xilight view: note: the panel is too large to draw\n");
        told_of_overflow_ = true;
        return;
    }
    // This frame's copies: the frame that last used them has finished.
    auto* vertex_bytes = static_cast<char*>(pass.host_memory(vertex_buffer));
    auto* index_bytes = static_cast<char*>(pass.host_memory(index_buffer));
    std::size_t vertex_at = 0, index_at = 0;
    for (int i = 0; i < data->CmdListsCount; ++i) {
        const ImDrawList* list = data->CmdLists[i];
        std::memcpy(vertex_bytes + vertex_at, list->VtxBuffer.Data, list->VtxBuffer.Size * sizeof(ImDrawVert));
        std::memcpy(index_bytes + index_at, list->IdxBuffer.Data, list->IdxBuffer.Size * sizeof(ImDrawIdx));
        vertex_at += list->VtxBuffer.Size * sizeof(ImDrawVert);
        index_at += list->IdxBuffer.Size * sizeof(ImDrawIdx);
    }

    const VkCommandBuffer cmd = pass.cmd;
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    const VkDescriptorSet set = pass.descriptor_set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
    const VkBuffer vertices = pass.buffer(vertex_buffer);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &zero);
    vkCmdBindIndexBuffer(cmd, pass.buffer(index_buffer), 0, sizeof(ImDrawIdx) == 2 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
    const Transform transform{{2.0f / data->DisplaySize.x, 2.0f / data->DisplaySize.y},
                              {-1.0f - data->DisplayPos.x * 2.0f / data->DisplaySize.x,
                               -1.0f - data->DisplayPos.y * 2.0f / data->DisplaySize.y}};
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(transform), &transform);

    const ImVec2 origin = data->DisplayPos, scale = data->FramebufferScale;
    std::uint32_t first_vertex = 0, first_index = 0;
    for (int i = 0; i < data->CmdListsCount; ++i) {
        const ImDrawList* list = data->CmdLists[i];
        for (const ImDrawCmd& c : list->CmdBuffer) {
            const float x0 = std::max((c.ClipRect.x - origin.x) * scale.x, 0.0f);
            const float y0 = std::max((c.ClipRect.y - origin.y) * scale.y, 0.0f);
            const float x1 = std::min((c.ClipRect.z - origin.x) * scale.x, float(pass.render_extent.width));
            const float y1 = std::min((c.ClipRect.w - origin.y) * scale.y, float(pass.render_extent.height));
            if (x1 <= x0 || y1 <= y0) continue;
            const VkRect2D scissor{{std::int32_t(x0), std::int32_t(y0)},
                                   {std::uint32_t(x1 - std::int32_t(x0)), std::uint32_t(y1 - std::int32_t(y0))}};
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdDrawIndexed(cmd, c.ElemCount, 1, first_index + c.IdxOffset, std::int32_t(first_vertex + c.VtxOffset), 0);
        }
        first_vertex += std::uint32_t(list->VtxBuffer.Size);
        first_index += std::uint32_t(list->IdxBuffer.Size);
    }
}

}  // namespace xilight::view
