#include "render/pipelines.hpp"

#include "gpu/layouts.hpp"
#include "gpu/shader.hpp"
#include "render/scene_buffers.hpp"
#include "scene/scene.hpp"
#include "spirv/built_in.h"
#include "spirv/variant_sources.h"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::render {
namespace {

using gpu::check;

using shaders::Variant;

struct GraphicsDesc {
    VkPipelineLayout layout;
    VkShaderModule vertex;
    VkShaderModule fragment;  // null: depth only
    bool colour;              // colour attachments (radiance_format), as many as `colours`
    bool specular;
    VkCullModeFlags cull;  // ignored when cull_is_dynamic
    bool cull_is_dynamic;
    VkCompareOp depth_compare;  // GREATER for the shadow maps: the light's depth is reversed
    std::uint32_t colours = 1;
    bool scene_vertices = true;  // the scene's vertex buffer; else the shader makes its vertices
    bool depth_write = true;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the attachments' (the camera's passes: RenderSettings::msaa)
    bool blend = false;  // alpha blending over what is drawn (glTF BLEND)
    // Bit k: the vertex shader reads attribute location k (0: forward.vert's
    // six with a fragment stage, else the position only).
    std::uint32_t attributes = 0;
    bool textures = false;       // some material has a texture
    bool vertex_colors = false;  // some vertex is not white
};

VkPipeline make_graphics(VkDevice device, const GraphicsDesc& d) {
    // forward.frag's and material.glsl's specialization constants, in constant_id order.
    const std::array<VkBool32, 3> constants{d.specular, d.textures, d.vertex_colors};
    const std::array<VkSpecializationMapEntry, 3> entries{{{0, 0, sizeof(VkBool32)},
                                                           {1, sizeof(VkBool32), sizeof(VkBool32)},
                                                           {2, 2 * sizeof(VkBool32), sizeof(VkBool32)}}};
    const VkSpecializationInfo spec{std::uint32_t(entries.size()), entries.data(), sizeof(constants), constants.data()};
    std::vector<VkPipelineShaderStageCreateInfo> stages = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = d.vertex, .pName = "main"}};
    if (d.fragment) {
        stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT, .module = d.fragment, .pName = "main",
                          .pSpecializationInfo = &spec});
    }
    const VkVertexInputBindingDescription binding{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    // forward.vert's inputs; the depth-only passes read the position only.
    const VkVertexInputAttributeDescription attributes[] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv0)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv1)},
        {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color)},
        {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)}};
    const std::uint32_t read = d.attributes ? d.attributes : d.fragment ? 0x3Fu : 0x1u;
    std::vector<VkVertexInputAttributeDescription> used;
    for (const VkVertexInputAttributeDescription& a : attributes) {
        if (read & (1u << a.location)) used.push_back(a);
    }
    const VkPipelineVertexInputStateCreateInfo vertex_input{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = d.scene_vertices ? 1u : 0u, .pVertexBindingDescriptions = &binding,
        .vertexAttributeDescriptionCount = d.scene_vertices ? static_cast<std::uint32_t>(used.size()) : 0u,
        .pVertexAttributeDescriptions = used.data()};
    const VkPipelineInputAssemblyStateCreateInfo assembly{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
        .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST};
    const VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                                     .viewportCount = 1, .scissorCount = 1};
    // glTF's front faces are counter-clockwise. The projections flip y for
    // Vulkan's downward framebuffer y, which Vulkan's own winding rule (its
    // area sign is taken in that flipped space) already accounts for.
    const VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = VK_POLYGON_MODE_FILL, .cullMode = d.cull, .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
        .depthBiasEnable = d.colour ? VK_TRUE : VK_FALSE, .lineWidth = 1.0f};
    const VkPipelineMultisampleStateCreateInfo multisample{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
        .rasterizationSamples = d.samples};
    const VkPipelineDepthStencilStateCreateInfo depth{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
        .depthTestEnable = VK_TRUE, .depthWriteEnable = d.depth_write ? VK_TRUE : VK_FALSE,
        .depthCompareOp = d.depth_compare};
    const std::uint32_t colours = d.colour ? d.colours : 0u;
    // Blending keeps the radiance's alpha (1) and mixes colour by the fragment's alpha.
    const VkPipelineColorBlendAttachmentState blending{
        .blendEnable = VK_TRUE, .srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA,
        .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, .colorBlendOp = VK_BLEND_OP_ADD,
        .srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO, .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
        .alphaBlendOp = VK_BLEND_OP_ADD, .colorWriteMask = 0xF};
    const std::vector<VkPipelineColorBlendAttachmentState> blend(
        colours, d.blend ? blending : VkPipelineColorBlendAttachmentState{.colorWriteMask = 0xF});
    const VkPipelineColorBlendStateCreateInfo colour{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                     .attachmentCount = colours,
                                                     .pAttachments = blend.data()};
    std::vector<VkDynamicState> dynamic = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (d.cull_is_dynamic) dynamic.push_back(VK_DYNAMIC_STATE_CULL_MODE);
    if (d.colour) dynamic.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    const VkPipelineDynamicStateCreateInfo dynamic_state{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                         .dynamicStateCount = static_cast<std::uint32_t>(dynamic.size()),
                                                         .pDynamicStates = dynamic.data()};
    const std::vector<VkFormat> colour_formats(colours, radiance_format);
    const VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                                  .colorAttachmentCount = colours,
                                                  .pColorAttachmentFormats = colour_formats.data(),
                                                  .depthAttachmentFormat = depth_format};
    const VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                            .pNext = &rendering,
                                            .stageCount = static_cast<std::uint32_t>(stages.size()),
                                            .pStages = stages.data(),
                                            .pVertexInputState = &vertex_input,
                                            .pInputAssemblyState = &assembly,
                                            .pViewportState = &viewport,
                                            .pRasterizationState = &raster,
                                            .pMultisampleState = &multisample,
                                            .pDepthStencilState = &depth,
                                            .pColorBlendState = &colour,
                                            .pDynamicState = &dynamic_state,
                                            .layout = d.layout};
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline), "creating a graphics pipeline");
    return pipeline;
}

// A shader module of the variant, named after its line in shaders/variants.txt.
gpu::ShaderModule module_of(VkDevice device, const ShaderCode& code, Variant v) {
    return gpu::ShaderModule(device, code[v], shaders::variant_sources[std::size_t(v)].symbol);
}

VkPipeline make_compute(VkDevice device, VkPipelineLayout layout, const ShaderCode& code, Variant v) {
    const gpu::ShaderModule module = module_of(device, code, v);
    const char* name = shaders::variant_sources[std::size_t(v)].symbol;
    const VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = module.handle(), .pName = "main"},
        .layout = layout};
    VkPipeline pipeline = VK_NULL_HANDLE;
    const std::string what = std::string("creating the ") + name + " pipeline";
    check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline), what.c_str());
    return pipeline;
}

// forward.frag's variant for a technique, with or without the probes' indirect light.
Variant forward_variant(Technique technique, bool probes) {
    switch (technique) {
        case Technique::phong: return probes ? Variant::forward_frag_phong_probes : Variant::forward_frag_phong;
        case Technique::hard: return probes ? Variant::forward_frag_hard_probes : Variant::forward_frag_hard;
        case Technique::seed: return probes ? Variant::forward_frag_seed_probes : Variant::forward_frag_seed;
        case Technique::soft: return probes ? Variant::forward_frag_soft_probes : Variant::forward_frag_soft;
        case Technique::pcf: return probes ? Variant::forward_frag_pcf_probes : Variant::forward_frag_pcf;
        case Technique::pcss: return probes ? Variant::forward_frag_pcss_probes : Variant::forward_frag_pcss;
    }
    throw std::logic_error("forward_variant: a technique without a forward shader");
}

}  // namespace

std::string pipeline_key(const graph::Graph& frame, const RenderSettings& settings, const SceneBuffers& buffers,
                         const ShaderCode& code) {
    std::string key;
    auto add = [&key](std::uint64_t value) { key += std::to_string(value) + ","; };
    std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over every word of SPIR-V
    auto hash_words = [&hash](const std::vector<std::uint32_t>& words) {
        for (std::uint32_t w : words) hash = (hash ^ w) * 1099511628211ull;
        hash = (hash ^ words.size()) * 1099511628211ull;
    };
    for (const std::vector<std::uint32_t>& words : code.modules) hash_words(words);
    add(hash);
    add(std::uint64_t(settings.technique));
    add(settings.msaa);
    for (bool flag : {buffers.has_specular, buffers.has_blend, buffers.has_mask, buffers.has_textures,
                      buffers.has_vertex_colors}) {
        add(flag);
    }
    for (const graph::PassDecl& pass : frame.passes()) {
        key += pass.name + ":";
        for (const VkDescriptorSetLayoutBinding& b : frame.set_layout_bindings(pass.name)) {
            add(b.binding);
            add(std::uint64_t(b.descriptorType));
            add(b.descriptorCount);
            add(b.stageFlags);
        }
        key += ";";
    }
    return key;
}

const ShaderCode& ShaderCode::built_in() {
    static const ShaderCode code = [] {
        ShaderCode built;
        for (std::size_t i = 0; i < shaders::variant_count; ++i) {
            const shaders::BuiltInWords& w = shaders::built_in_words[i];
            built.modules[i].assign(w.words, w.words + w.count);
        }
        return built;
    }();
    return code;
}

Samplers::Samplers(const gpu::Context& context) : device_(context.device()) {
    auto make = [&](VkFilter filter, const char* what) {
        const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                       .magFilter = filter, .minFilter = filter,
                                       .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                       .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                       .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
        VkSampler sampler = VK_NULL_HANDLE;
        check(vkCreateSampler(device_, &info, nullptr, &sampler), what);
        return sampler;
    };
    nearest = make(VK_FILTER_NEAREST, "creating the nearest sampler");
    try {
        linear = make(VK_FILTER_LINEAR, "creating the linear sampler");
    } catch (...) {
        vkDestroySampler(device_, nearest, nullptr);
        throw;
    }
}

Samplers::~Samplers() {
    vkDestroySampler(device_, linear, nullptr);
    vkDestroySampler(device_, nearest, nullptr);
}

Pipelines::Pipelines(const gpu::Context& context, const graph::Graph& frame, const FramePasses& passes,
                     const RenderSettings& settings,
                     const SceneBuffers& buffers, VkDescriptorSetLayout material_layout, const ShaderCode& code)
    : device_(context.device()), key_(pipeline_key(frame, settings, buffers, code)) {
    // A pass's set layout is the one the graph derives from its declared uses.
    auto layouts = [&](PassPipeline& p, graph::PassHandle pass, VkShaderStageFlags push_stages, std::uint32_t push_bytes) {
        const char* name = frame.passes()[pass.index].name.c_str();
        p.set_layout = gpu::create_set_layout(device_, frame.set_layout_bindings(pass), name);
        p.layout = gpu::create_pipeline_layout(device_, p.set_layout, push_stages, push_bytes, name);
    };
    const bool probes = passes.gi_relight.has_value();
    // Without shadow passes (no light with something to shadow) every
    // technique lights every point as phong does: its shader declares no maps.
    const bool shadows = passes.shadow.has_value();
    const Technique technique = shadows ? settings.technique : Technique::phong;
    try {
        const char* forward_name = frame.passes()[passes.forward.index].name.c_str();
        forward.set_layout = gpu::create_set_layout(device_, frame.set_layout_bindings(passes.forward), forward_name);
        forward.layout = gpu::create_pipeline_layout(device_, {forward.set_layout, material_layout}, 0, 0, forward_name);
        const gpu::ShaderModule vert = module_of(device_, code, Variant::forward_vert);
        const gpu::ShaderModule frag = module_of(device_, code, forward_variant(technique, probes));
        const auto camera_samples = static_cast<VkSampleCountFlagBits>(settings.msaa);
        const GraphicsDesc forward_desc{.layout = forward.layout, .vertex = vert.handle(), .fragment = frag.handle(),
                                        .colour = true, .specular = buffers.has_specular, .cull = VK_CULL_MODE_NONE,
                                        .cull_is_dynamic = true, .depth_compare = VK_COMPARE_OP_LESS,
                                        .samples = camera_samples, .textures = buffers.has_textures,
                                        .vertex_colors = buffers.has_vertex_colors};
        forward.pipeline = make_graphics(device_, forward_desc);
        if (buffers.has_blend) {
            GraphicsDesc blended = forward_desc;
            blended.depth_write = false;
            blended.blend = true;
            forward_blend = make_graphics(device_, blended);
        }
        if (shadows) {
            layouts(shadow, *passes.shadow, VK_SHADER_STAGE_VERTEX_BIT, sizeof(std::uint32_t));  // the layer
            const gpu::ShaderModule shadow_vert_module = module_of(device_, code, Variant::shadow_vert);
            shadow.pipeline = make_graphics(device_, {shadow.layout, shadow_vert_module.handle(), VK_NULL_HANDLE, false,
                                                      false, VK_CULL_MODE_NONE, true, VK_COMPARE_OP_GREATER});
            if (buffers.has_mask) {
                // Its own layout: the shadow pass's set, then the draw's material.
                shadow_masked.layout = gpu::create_pipeline_layout(device_, {shadow.set_layout, material_layout},
                                                                   VK_SHADER_STAGE_VERTEX_BIT, sizeof(std::uint32_t),
                                                                   "masked shadow");
                const gpu::ShaderModule masked_vert = module_of(device_, code, Variant::shadow_masked_vert);
                const gpu::ShaderModule mask_frag = module_of(device_, code, Variant::shadow_mask_frag);
                shadow_masked.pipeline = make_graphics(
                    device_, {.layout = shadow_masked.layout, .vertex = masked_vert.handle(), .fragment = mask_frag.handle(),
                              .colour = false, .specular = false, .cull = VK_CULL_MODE_NONE, .cull_is_dynamic = true,
                              .depth_compare = VK_COMPARE_OP_GREATER, .attributes = 0x1Du,  // position, uv0, uv1, colour
                              .textures = buffers.has_textures, .vertex_colors = buffers.has_vertex_colors});
            }
            layouts(combine, *passes.combine, 0, 0);
            combine.pipeline = make_compute(device_, combine.layout, code, Variant::combine_comp);
        }
        if (probes) {
            layouts(gi_direct, *passes.gi_direct, 0, 0);
            // The probes' direct light is shadowed as the frame's is: not at all, binary, or soft.
            const Variant direct = !shadows ? Variant::gi_direct_comp
                                   : settings.technique == Technique::soft ? Variant::gi_direct_soft_comp
                                                                           : Variant::gi_direct_shadowed_comp;
            gi_direct.pipeline = make_compute(device_, gi_direct.layout, code, direct);
            layouts(gi_check, *passes.gi_check, 0, 0);
            // A still frame extrapolates the tail of its updates; the viewer converges over frames.
            const bool extrapolate = passes.gi_extrapolate.has_value();
            gi_check.pipeline = make_compute(device_, gi_check.layout, code,
                                             extrapolate ? Variant::gi_check_extrapolated_comp : Variant::gi_check_comp);
            layouts(gi_relight, *passes.gi_relight, 0, 0);
            gi_relight.pipeline = make_compute(device_, gi_relight.layout, code, Variant::gi_relight_comp);
            layouts(gi_blend, *passes.gi_blend, 0, 0);
            gi_blend.pipeline = make_compute(device_, gi_blend.layout, code,
                                             extrapolate ? Variant::gi_blend_kept_comp : Variant::gi_blend_comp);
            if (extrapolate) {
                layouts(gi_extrapolate, *passes.gi_extrapolate, 0, 0);
                gi_extrapolate.pipeline =
                    make_compute(device_, gi_extrapolate.layout, code, Variant::gi_extrapolate_comp);
            }
            layouts(gi_surface, *passes.gi_surface, 0, 0);
            const gpu::ShaderModule surface = module_of(device_, code, Variant::gi_surface_frag);
            gi_surface.pipeline = make_graphics(device_, {gi_surface.layout, vert.handle(), surface.handle(), true, false,
                                                          VK_CULL_MODE_NONE, true, VK_COMPARE_OP_LESS, 2});
            layouts(gi_gather, *passes.gi_gather, 0, 0);
            gi_gather.pipeline = make_compute(device_, gi_gather.layout, code, Variant::gi_gather_comp);
            if (passes.probe_view) {
                layouts(probe_view, *passes.probe_view, 0, 0);
                const gpu::ShaderModule view_vert = module_of(device_, code, Variant::probe_view_vert);
                const gpu::ShaderModule view_frag = module_of(device_, code, Variant::probe_view_frag);
                probe_view.pipeline = make_graphics(device_, {probe_view.layout, view_vert.handle(), view_frag.handle(), true,
                                                              false, VK_CULL_MODE_NONE, false, VK_COMPARE_OP_LESS, 1,
                                                              false, false, camera_samples});
            }
        }
    } catch (...) {
        destroy();
        throw;
    }
}

void Pipelines::release(PassPipeline& p) {
    if (p.pipeline) vkDestroyPipeline(device_, p.pipeline, nullptr);
    if (p.layout) vkDestroyPipelineLayout(device_, p.layout, nullptr);
    if (p.set_layout) vkDestroyDescriptorSetLayout(device_, p.set_layout, nullptr);
    p = {};
}

Pipelines::~Pipelines() { destroy(); }

void Pipelines::destroy() {
    if (forward_blend) vkDestroyPipeline(device_, forward_blend, nullptr);
    forward_blend = VK_NULL_HANDLE;
    for (PassPipeline* p : {&forward, &shadow, &shadow_masked, &combine, &gi_direct, &gi_check, &gi_relight, &gi_blend, &gi_extrapolate, &gi_surface,
                            &gi_gather, &probe_view}) {
        release(*p);
    }
}

}  // namespace xilight::render
