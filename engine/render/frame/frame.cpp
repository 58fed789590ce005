#include "render/frame/frame.hpp"

#include "render/frame/forward_shading.hpp"
#include "render/frame/debug_views.hpp"
#include "render/frame/readback.hpp"
#include "render/frame/shadow_maps.hpp"
#include "render/frame_uniforms.hpp"

#include <algorithm>
#include <stdexcept>

namespace xilight::render {

bool has_shadow_maps(const std::vector<LightView>& lights) {
    return std::any_of(lights.begin(), lights.end(), [](const LightView& v) { return v.has_maps(); });
}

namespace {

// The caller's passes, which read the radiance (FrameOutput::consume).
class CallerPasses final : public FrameFeature {
public:
    explicit CallerPasses(std::function<void(graph::Graph&, graph::ImageHandle)> consume) : consume_(std::move(consume)) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override { consume_(g, frame_radiance(board, "the output")); }
    const char* name() const override { return "output"; }

private:
    std::function<void(graph::Graph&, graph::ImageHandle)> consume_;
};

}  // namespace

std::size_t FrameFeatures::feature_of(std::uint32_t pass) const {
    const auto after = std::upper_bound(first_pass.begin(), first_pass.end(), pass);
    if (after == first_pass.begin()) throw std::logic_error("feature_of: a pass before the first feature's");
    return std::size_t(after - first_pass.begin()) - 1;
}

DeclaredFrame declare_frame(const FrameInputs& in) {
    DeclaredFrame frame;
    const RenderSettings& s = in.settings;
    auto add = [&](std::unique_ptr<FrameFeature> feature) { frame.features.list.push_back(std::move(feature)); };
    // No light with maps (phong, or nothing to shadow): no shadow passes.
    if (has_shadow_maps(in.lights)) add(std::make_unique<ShadowMaps>(in.lights, in.samplers, in.drawing));
    if (in.probes) {
        auto probes = std::make_unique<ProbeGi>(*in.probes, s.size, in.samplers, in.drawing);
        frame.features.probes = probes.get();
        add(std::move(probes));
    }
    // With multisampling, the last pass that draws into the multisampled
    // radiance resolves it: the last debug view when one draws, else the forward pass.
    const std::vector<const DebugView*> views = views_drawn(s.show, in.probes.has_value());
    add(std::make_unique<ForwardShading>(s, in.hemisphere, in.samplers, in.drawing, views.empty()));
    for (std::size_t i = 0; i < views.size(); ++i) add(views[i]->make({s, in.samplers, i + 1 == views.size()}));
    if (in.consume) {
        add(std::make_unique<CallerPasses>(in.consume));
    } else if (in.readback) {
        add(std::make_unique<Readback>(*in.readback, s.size));
    } else {
        throw std::logic_error("declare_frame: the frame has no output (neither consume nor readback)");
    }

    graph::Graph& g = frame.graph;
    FrameBlackboard board;
    // Written by the host for each frame (frames in flight have a copy each).
    frame.uniforms = g.create_buffer({"frame_uniforms", sizeof(FrameUniforms), graph::HostAccess::write});
    board.put(SceneGeometry{frame.uniforms, g.import_buffer(in.vertices), g.import_buffer(in.indices)});
    for (const std::unique_ptr<FrameFeature>& feature : frame.features.list) {
        frame.features.first_pass.push_back(std::uint32_t(g.passes().size()));
        feature->add_passes(g, board);
    }
    return frame;
}

}  // namespace xilight::render
