#include "render/frame/probe_gi.hpp"

#include "render/frame/shadow_maps.hpp"

#include <cstring>

namespace xilight::render {

void ProbeGi::add_passes(graph::Graph& g, FrameBlackboard& board) {
    const SceneGeometry& geometry = board.get<SceneGeometry>("the probes");
    const ShadowTexture* shadow = board.find<ShadowTexture>();
    shadowed_ = shadow != nullptr;
    // The probes' own uniform block, written by the host for each frame (write_host).
    uniforms_ = g.create_buffer({"probe_uniforms", sizeof(ProbeUniforms), graph::HostAccess::write});
    const graph::BufferHandle probes = g.import_buffer(in_.buffers.probes);
    const graph::ImageHandle irradiance =
        add_updates(g, geometry, shadow ? std::optional(shadow->combined) : std::nullopt, probes);
    board.put(ProbeIrradiance{irradiance, probes, uniforms_, in_.probes});
    GatheredIndirect gathered = add_gather(g, geometry, irradiance, probes);
    gathered.uniforms = uniforms_;
    board.put(gathered);
}

void ProbeGi::write_host(graph::ExecutableGraph& frame) const {
    std::memcpy(frame.host_memory(uniforms_), &in_.uniforms, sizeof in_.uniforms);
}

void ProbeGi::create_pipelines(const PipelineInputs& in) {
    using shaders::Variant;
    auto made = std::make_unique<ProbeGiPipelines>(in.context.device());
    PipelineSet& set = made->owned;
    made->direct = set.layouts(in.frame, direct_);
    // The probes' direct light is shadowed as the frame's is: not at all, binary, or soft.
    const Variant direct = !shadowed_                              ? Variant::gi_direct_comp
                           : in.settings.technique == Technique::soft ? Variant::gi_direct_soft_comp
                                                                      : Variant::gi_direct_shadowed_comp;
    made->direct.pipeline = set.compute(made->direct.layout, in.code, direct);
    // A still frame extrapolates the tail of its updates; the viewer converges over frames.
    const bool extrapolate = extrapolate_.has_value();
    made->check = set.layouts(in.frame, check_);
    made->check.pipeline =
        set.compute(made->check.layout, in.code, extrapolate ? Variant::gi_check_extrapolated_comp : Variant::gi_check_comp);
    made->relight = set.layouts(in.frame, relight_);
    made->relight.pipeline = set.compute(made->relight.layout, in.code, Variant::gi_relight_comp);
    made->blend = set.layouts(in.frame, blend_);
    made->blend.pipeline =
        set.compute(made->blend.layout, in.code, extrapolate ? Variant::gi_blend_kept_comp : Variant::gi_blend_comp);
    if (extrapolate) {
        made->extrapolate = set.layouts(in.frame, *extrapolate_);
        made->extrapolate.pipeline = set.compute(made->extrapolate.layout, in.code, Variant::gi_extrapolate_comp);
    }
    made->surface = set.layouts(in.frame, surface_);
    const gpu::ShaderModule vertex = set.module(in.code, Variant::forward_vert);
    const gpu::ShaderModule surface = set.module(in.code, Variant::gi_surface_frag);
    made->surface.pipeline = set.graphics({made->surface.layout, vertex.handle(), surface.handle(), true, false,
                                           VK_CULL_MODE_NONE, true, VK_COMPARE_OP_LESS, 2});
    made->gather = set.layouts(in.frame, gather_);
    made->gather.pipeline = set.compute(made->gather.layout, in.code, Variant::gi_gather_comp);
    pipelines_ = std::move(made);
}

}  // namespace xilight::render
