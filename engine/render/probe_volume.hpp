// The probes' part of the scene that does not change while the geometry
// stays: where the probes are, what each of their rays hits and which probes
// light each hit, captured once on the CPU (engine/gi), and the triangles of
// each probe cell against which the gather tests which probes each pixel
// sees (gi/cell_bvhs.hpp), all put on the
// GPU for the probes' passes (frame/probe_gi.hpp) to import.
#pragma once

#include "gi/probe_atlas.hpp"
#include "gi/probe_grid.hpp"
#include "gpu/buffer.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"
#include "xilight/graph/graph.hpp"

#include <cstdint>
#include <vector>

namespace xilight::render {

inline constexpr std::uint32_t irradiance_interior = 6;  // texels per side of a tile (gi_blend.comp's N)
inline constexpr float probe_bias = 0.2f;  // how far shading points move off a surface, in minimum spacings
inline constexpr std::uint32_t default_probe_budget = 512;
inline constexpr VkFormat probe_irradiance_format = VK_FORMAT_R32G32B32A32_SFLOAT;

// The probes' read-only buffers as a frame graph imports them.
struct ProbeBuffers {
    graph::ImportedBuffer probes, hits, blend_terms, hit_weights;  // gi_capture's results (shaders/gi_*.comp)
    graph::ImportedBuffer bvh_nodes, bvh_triangles, bvh_trees;     // the cells' BVHs, for the gather
};

class ProbeVolume {
public:
    // `direct_lights[i]`: primitive i's emission is a direct light of the frame.
    // `camera`: where the frame is seen from, which decides the grid's outer
    // layers (gi::with_outer_layers). Throws std::invalid_argument for probe
    // settings the scene cannot have.
    ProbeVolume(const gpu::Context& context, const scene::Scene& scene, const ProbeSettings& settings,
                const std::vector<bool>& direct_lights, glm::vec3 camera);

    const gi::ProbeGrid& grid() const { return grid_; }
    const gi::AtlasLayout& irradiance_layout() const { return irradiance_; }
    std::uint32_t rays() const { return rays_; }
    std::uint32_t active() const { return active_; }
    std::uint32_t relocated() const { return relocated_; }
    std::uint32_t max_updates() const { return max_updates_; }
    double capture_ms() const { return capture_ms_; }  // CPU: the BVH, tracing, relocation and the hits' probes

    // What a frame graph imports of them: read-only data, in the state the set-up left it.
    ProbeBuffers imports() const;

private:
    struct Captured;
    static Captured capture(const scene::Scene& scene, const ProbeSettings& settings,
                            const std::vector<bool>& direct_lights, glm::vec3 camera);
    ProbeVolume(const gpu::Context& context, const scene::Scene& scene, const ProbeSettings& settings, Captured&& c);

    gi::ProbeGrid grid_;
    gi::AtlasLayout irradiance_;
    std::uint32_t rays_ = 0;
    std::uint32_t active_ = 0, relocated_ = 0, max_updates_ = 0;
    double capture_ms_ = 0.0;
    gpu::Buffer probes_, hits_, blend_terms_, weights_, bvh_nodes_, bvh_triangles_, bvh_trees_;
};

// How many updates (bounces) a still frame may need: enough for light
// reflected by the most reflective surface to fall below the tolerance.
std::uint32_t default_max_updates(const scene::Scene& scene, float tolerance);

}  // namespace xilight::render
