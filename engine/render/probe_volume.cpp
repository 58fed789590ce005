#include "render/probe_volume.hpp"

#include "gi/cell_bvhs.hpp"
#include "gi/probe_blend.hpp"
#include "gi/probe_capture.hpp"
#include "gi/probe_weights.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace xilight::render {
namespace {

VkDeviceSize bytes(std::size_t count, std::size_t size) { return static_cast<VkDeviceSize>(std::max<std::size_t>(count, 1) * size); }

}  // namespace

struct ProbeVolume::Captured {
    gi::ProbeCapture capture;
    std::vector<gi::ProbeWeights> weights;
    gi::CellBvhs bvh;
    double ms = 0.0;
};

ProbeVolume::Captured ProbeVolume::capture(const scene::Scene& scene, const ProbeSettings& settings,
                                           const std::vector<bool>& direct_lights, glm::vec3 camera) {
    const auto start = std::chrono::steady_clock::now();
    const gi::SceneBvh traced = gi::build_scene_bvh(scene, direct_lights);
    const std::uint32_t budget = settings.budget.value_or(default_probe_budget);
    const gi::ProbeGrid grid = gi::with_outer_layers(
        gi::fit_probe_grid(scene.bounds.min, scene.bounds.max, budget, settings.spacing), traced.triangles,
        camera);
    Captured c{gi::capture_probes(traced, grid, settings.rays), {}, {}, 0.0};
    // A grid over a solid object's bounds lies mostly inside it, where probes
    // are switched off: light reaches such a model from around it, so its
    // grid reaches a cell beyond the bounds on every side.
    if (2 * c.capture.active < grid.probe_count()) {
        const glm::vec3 margin = grid.spacing;
        const gi::ProbeGrid around =
            gi::fit_probe_grid(scene.bounds.min - margin, scene.bounds.max + margin, budget, settings.spacing);
        gi::ProbeCapture outside = gi::capture_probes(traced, around, settings.rays);
        if (outside.active > c.capture.active) c.capture = std::move(outside);
    }
    c.weights = gi::hit_weights(c.capture, traced.bvh, probe_bias * c.capture.grid.min_spacing());
    c.bvh = gi::cell_bvhs(c.capture, traced.triangles);
    c.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return c;
}

std::uint32_t default_max_updates(const scene::Scene& scene, float tolerance) {
    float reflectance = 0.0f;
    for (const scene::Material& m : scene.materials) {
        const glm::vec3 albedo = scene::mean_base_color(scene, m) * (1.0f - m.metallic);
        reflectance = std::max({reflectance, albedo.r, albedo.g, albedo.b});
    }
    if (reflectance <= 0.0f) return 2;
    if (reflectance >= 0.999f) return 64;
    const double bounces = std::ceil(std::log(static_cast<double>(tolerance)) / std::log(static_cast<double>(reflectance)));
    return static_cast<std::uint32_t>(std::clamp(bounces + 2.0, 2.0, 64.0));
}

ProbeVolume::ProbeVolume(const gpu::Context& context, const scene::Scene& scene, const ProbeSettings& settings,
                         const std::vector<bool>& direct_lights, glm::vec3 camera)
    : ProbeVolume(context, scene, settings, capture(scene, settings, direct_lights, camera)) {}

ProbeVolume::ProbeVolume(const gpu::Context& context, const scene::Scene& scene, const ProbeSettings& settings,
                         Captured&& c)
    : grid_(c.capture.grid),
      irradiance_(gi::AtlasLayout::for_probes(grid_.probe_count(), irradiance_interior)),
      rays_(static_cast<std::uint32_t>(c.capture.directions.size())),
      active_(c.capture.active),
      relocated_(c.capture.relocated),
      max_updates_(settings.max_updates.value_or(default_max_updates(scene, settings.tolerance))),
      capture_ms_(c.ms),
      probes_(context, bytes(c.capture.probes.size(), sizeof(glm::vec4)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
              "probe positions"),
      hits_(context, bytes(c.capture.hits.size(), sizeof(gi::ProbeRayHit)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
            "probe ray hits"),
      blend_terms_(context, bytes(std::size_t{irradiance_interior} * irradiance_interior * rays_, sizeof(gi::BlendTerm)),
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "probe blend terms"),
      weights_(context, bytes(c.weights.size(), sizeof(gi::ProbeWeights)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
               "probe hit weights"),
      bvh_nodes_(context, bytes(c.bvh.packed.nodes.size(), sizeof(gi::PackedBvhNode)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 "probe cell BVH nodes"),
      bvh_triangles_(context, bytes(c.bvh.packed.triangles.size(), sizeof(glm::vec4)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     "probe cell BVH triangles"),
      bvh_trees_(context, bytes(c.bvh.trees.size(), sizeof(glm::uvec2)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                 "probe cell BVH trees") {
    probes_.upload(std::span<const glm::vec4>(c.capture.probes));
    hits_.upload(std::span<const gi::ProbeRayHit>(c.capture.hits));
    weights_.upload(std::span<const gi::ProbeWeights>(c.weights));
    blend_terms_.upload(std::span<const gi::BlendTerm>(gi::blend_terms(c.capture.directions, irradiance_interior)));
    bvh_nodes_.upload(std::span<const gi::PackedBvhNode>(c.bvh.packed.nodes));
    bvh_triangles_.upload(std::span<const glm::vec4>(c.bvh.packed.triangles));
    bvh_trees_.upload(std::span<const glm::uvec2>(c.bvh.trees));
}

ProbeBuffers ProbeVolume::imports() const {
    auto import = [](const char* name, const gpu::Buffer& buffer) {
        return graph::ImportedBuffer{.desc = {name, buffer.size()}, .buffer = buffer.handle()};
    };
    return {.probes = import("probe_positions", probes_),
            .hits = import("probe_ray_hits", hits_),
            .blend_terms = import("probe_blend_terms", blend_terms_),
            .hit_weights = import("probe_hit_weights", weights_),
            .bvh_nodes = import("probe_cell_bvh_nodes", bvh_nodes_),
            .bvh_triangles = import("probe_cell_bvh_triangles", bvh_triangles_),
            .bvh_trees = import("probe_cell_bvh_trees", bvh_trees_)};
}
}  // namespace xilight::render
