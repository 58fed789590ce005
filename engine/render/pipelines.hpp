// Pipelines of the frame's passes, their descriptor-set layouts derived from
// the uses each pass declares in the frame graph. Only the passes the frame
// has get a pipeline: phong has no shadow pipelines, a frame without probes
// no GI pipelines.
#pragma once

#include "gpu/context.hpp"
#include "render/scene_buffers.hpp"
#include "render/settings.hpp"
#include "xilight/graph/graph.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace xilight::render {

inline constexpr VkFormat radiance_format = VK_FORMAT_R32G32B32A32_SFLOAT;  // linear radiance, exact in EXR
inline constexpr VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
inline constexpr VkFormat combined_shadow_format = VK_FORMAT_R32G32_SFLOAT;  // test depth, thickness

struct PassPipeline {
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

// SPIR-V of the frame's shaders. built_in() is what shaders/ compiled to at
// build time; the viewer swaps in code it recompiled from edited sources.
struct ShaderCode {
    std::vector<std::uint32_t> forward_vert;
    std::vector<std::uint32_t> forward_frag[6][2];  // [Technique: TECHNIQUE=0 to 5][PROBES=0, 1]
    std::vector<std::uint32_t> shadow_vert;
    std::vector<std::uint32_t> shadow_masked_vert, shadow_mask_frag;  // alphaMode MASK's shadows
    std::vector<std::uint32_t> combine_comp;
    std::vector<std::uint32_t> gi_direct_comp[3];  // [SHADOWS=0 none, 1 binary, 2 soft]
    std::vector<std::uint32_t> gi_check_comp[2];  // [EXTRAPOLATE=0, 1]
    std::vector<std::uint32_t> gi_relight_comp;
    std::vector<std::uint32_t> gi_blend_comp[2];  // [KEEP_CHANGE=0, 1]
    std::vector<std::uint32_t> gi_extrapolate_comp;
    std::vector<std::uint32_t> gi_surface_frag;
    std::vector<std::uint32_t> gi_gather_comp;
    std::vector<std::uint32_t> probe_view_vert, probe_view_frag;

    static const ShaderCode& built_in();
    bool operator==(const ShaderCode&) const = default;
};

// The samplers the passes declare with their uses (so they exist before the graph).
class Samplers {
public:
    explicit Samplers(const gpu::Context& context);
    ~Samplers();
    Samplers(const Samplers&) = delete;
    Samplers& operator=(const Samplers&) = delete;
    VkSampler nearest = VK_NULL_HANDLE;  // texelFetch of the shadow textures
    VkSampler linear = VK_NULL_HANDLE;   // the probes' atlases, clamped (their tiles have borders)

private:
    VkDevice device_;
};

// The names of the passes whose declared uses give each pipeline its layout.
inline constexpr const char* forward_pass = "forward";
inline constexpr const char* shadow_pass = "shadow_back_faces_culled";  // a cube face's: with its name after "_"
inline constexpr const char* combine_pass = "combine";
inline constexpr const char* gi_direct_pass = "gi_direct";
inline constexpr const char* gi_check_pass = "gi_check_1";      // and every later update's
inline constexpr const char* gi_relight_pass = "gi_relight_1";
inline constexpr const char* gi_blend_pass = "gi_blend_1";
inline constexpr const char* gi_extrapolate_pass = "gi_extrapolate";
inline constexpr const char* gi_surface_pass = "gi_surface";
inline constexpr const char* gi_gather_pass = "gi_gather";
inline constexpr const char* probe_view_pass = "probe_view";

// What decides a frame's pipelines: the shaders' code, the settings and
// scene flags they are built for, and every pass's name and set layout. Two
// frames with the same key can share one Pipelines (a scene in a new pose).
std::string pipeline_key(const graph::Graph& frame, const RenderSettings& settings, const SceneBuffers& buffers,
                         const ShaderCode& code);

class Pipelines {
public:
    // `material_layout`: the forward pass's set 1 (MaterialSet).
    Pipelines(const gpu::Context& context, const graph::Graph& frame, const RenderSettings& settings,
              const SceneBuffers& buffers, VkDescriptorSetLayout material_layout, const ShaderCode& code);
    ~Pipelines();
    Pipelines(const Pipelines&) = delete;
    Pipelines& operator=(const Pipelines&) = delete;

    PassPipeline forward;  // set 0 the graph's, set 1 the draw's material
    VkPipeline forward_blend = VK_NULL_HANDLE;  // forward's layout, alpha-blended, no depth writes; scenes with BLEND only
    PassPipeline shadow;   // cull mode is dynamic
    PassPipeline shadow_masked;  // MASK materials: set 1 their material; no set layout of its own
    PassPipeline combine;
    PassPipeline gi_direct, gi_check, gi_relight, gi_blend, gi_extrapolate;
    PassPipeline gi_surface;
    PassPipeline gi_gather;
    PassPipeline probe_view;  // no vertex buffer; depth tested, not written

    const std::string& key() const { return key_; }  // pipeline_key of what it was made for

private:
    void release(PassPipeline& p);
    void destroy();
    VkDevice device_;
    std::string key_;
};

}  // namespace xilight::render
