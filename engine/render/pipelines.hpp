// Pipelines of the frame's passes, their descriptor-set layouts derived from
// the uses each pass declares in the frame graph. Only the passes the frame
// has get a pipeline: phong has no shadow pipelines, a frame without probes
// no GI pipelines.
#pragma once

#include "gpu/context.hpp"
#include "render/scene_buffers.hpp"
#include "render/settings.hpp"
#include "spirv/variants.h"
#include "xilight/graph/graph.hpp"

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>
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

// SPIR-V of the frame's shaders, one module per line of shaders/variants.txt.
// built_in() is what shaders/ compiled to at build time; the viewer swaps in
// code it recompiled from edited sources.
struct ShaderCode {
    std::array<std::vector<std::uint32_t>, shaders::variant_count> modules;

    const std::vector<std::uint32_t>& operator[](shaders::Variant v) const { return modules[std::size_t(v)]; }
    std::vector<std::uint32_t>& operator[](shaders::Variant v) { return modules[std::size_t(v)]; }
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

// The frame's passes that pipelines are made for, as the pass builders added
// them; absent where the frame has no such pass. A pass's declared uses give
// its pipeline's set layout; passes alike (every shadow map, every update)
// share the first one's.
struct FramePasses {
    graph::PassHandle forward;
    std::optional<graph::PassHandle> shadow, combine;
    std::optional<graph::PassHandle> gi_direct, gi_check, gi_relight, gi_blend, gi_extrapolate;
    std::optional<graph::PassHandle> gi_surface, gi_gather, probe_view;
    std::vector<graph::PassHandle> probes;  // every pass of the probes' indirect light (their share of the time)
};

// What decides a frame's pipelines: the shaders' code, the settings and
// scene flags they are built for, and every pass's name and set layout. Two
// frames with the same key can share one Pipelines (a scene in a new pose).
std::string pipeline_key(const graph::Graph& frame, const RenderSettings& settings, const SceneBuffers& buffers,
                         const ShaderCode& code);

class Pipelines {
public:
    // `material_layout`: the forward pass's set 1 (MaterialSet).
    Pipelines(const gpu::Context& context, const graph::Graph& frame, const FramePasses& passes,
              const RenderSettings& settings,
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
