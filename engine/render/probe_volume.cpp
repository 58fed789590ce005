#include "render/probe_volume.hpp"

#include "gi/depth_moments.hpp"
#include "gi/probe_blend.hpp"
#include "gi/probe_capture.hpp"
#include "gi/probe_weights.hpp"
#include "xilight/graph/executable.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace xilight::render {
namespace {

using graph::Usage;

// The state the set-up leaves the depth moments in, and every frame finds them in.
const graph::ResourceState sampled_anywhere{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL};

VkDeviceSize bytes(std::size_t count, std::size_t size) { return static_cast<VkDeviceSize>(std::max<std::size_t>(count, 1) * size); }

}  // namespace

struct ProbeVolume::Captured {
    gi::ProbeCapture capture;
    gi::DepthMoments depth;
    std::vector<gi::ProbeWeights> weights;
    double ms = 0.0;
};

ProbeVolume::Captured ProbeVolume::capture(const scene::Scene& scene, const ProbeSettings& settings,
                                           const std::vector<bool>& direct_lights) {
    const auto start = std::chrono::steady_clock::now();
    const std::uint32_t budget = settings.budget.value_or(default_probe_budget);
    const gi::ProbeGrid grid = gi::fit_probe_grid(scene.bounds.min, scene.bounds.max, budget, settings.spacing);
    Captured c{gi::capture_probes(scene, grid, settings.rays, direct_lights), {}, {}, 0.0};
    // A grid over a solid object's bounds lies mostly inside it, where probes
    // are switched off: light reaches such a model from around it, so its
    // grid reaches a cell beyond the bounds on every side.
    if (2 * c.capture.active < grid.probe_count()) {
        const glm::vec3 margin = grid.spacing;
        const gi::ProbeGrid around =
            gi::fit_probe_grid(scene.bounds.min - margin, scene.bounds.max + margin, budget, settings.spacing);
        gi::ProbeCapture outside = gi::capture_probes(scene, around, settings.rays, direct_lights);
        if (outside.active > c.capture.active) c.capture = std::move(outside);
    }
    c.depth = gi::depth_moments(c.capture, depth_interior);
    c.weights = gi::hit_weights(c.capture, c.depth, probe_bias * grid.min_spacing());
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
                         const std::vector<bool>& direct_lights)
    : ProbeVolume(context, scene, settings, capture(scene, settings, direct_lights)) {}

ProbeVolume::ProbeVolume(const gpu::Context& context, const scene::Scene& scene, const ProbeSettings& settings,
                         Captured&& c)
    : grid_(c.capture.grid),
      irradiance_(gi::AtlasLayout::for_probes(grid_.probe_count(), irradiance_interior)),
      depth_layout_(c.depth.layout),
      rays_(static_cast<std::uint32_t>(c.capture.directions.size())),
      max_distance_(c.capture.max_distance),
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
      depth_(context, probe_depth_format, {depth_layout_.width(), depth_layout_.height()},
             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, "probe depth moments") {
    probes_.upload(std::span<const glm::vec4>(c.capture.probes));
    hits_.upload(std::span<const gi::ProbeRayHit>(c.capture.hits));
    weights_.upload(std::span<const gi::ProbeWeights>(c.weights));
    blend_terms_.upload(std::span<const gi::BlendTerm>(gi::blend_terms(c.capture.directions, irradiance_interior)));

    // The depth moments into their image, by a one-pass graph run once.
    gpu::Buffer staging(context, bytes(c.depth.texels.size(), sizeof(glm::vec2)), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                        "probe depth moments, staging");
    staging.upload(std::span<const glm::vec2>(c.depth.texels));
    graph::Graph g;
    const graph::BufferHandle source = g.import_buffer({.desc = {"probe_depth_staging", staging.size()},
                                                        .buffer = staging.handle()});
    graph::ImageHandle target = g.import_image({.desc = {"probe_depth", probe_depth_format, depth_.extent()},
                                                .image = depth_.handle(),
                                                .view = depth_.view(),
                                                .final = sampled_anywhere});
    const VkExtent2D extent = depth_.extent();
    g.add_pass("gi_upload_depth_moments", graph::PassKind::transfer,
               [&](graph::PassBuilder& b) {
                   b.read(source, Usage::transfer_src);
                   target = b.write(target, Usage::transfer_dst);
               },
               [source, target, extent](const graph::PassContext& pass) {
                   const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                                  .imageExtent = {extent.width, extent.height, 1}};
                   vkCmdCopyBufferToImage(pass.cmd, pass.buffer(source), pass.image(target),
                                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
               });
    graph::ExecutableGraph setup(context.graph_device(), std::move(g), {.timestamps = false});
    context.submit_and_wait([&](VkCommandBuffer cmd) { setup.record(cmd); });
}

graph::BufferHandle ProbeVolume::import_probes(graph::Graph& g) const {
    return g.import_buffer({.desc = {"probe_positions", probes_.size()}, .buffer = probes_.handle()});
}

graph::BufferHandle ProbeVolume::import_hits(graph::Graph& g) const {
    return g.import_buffer({.desc = {"probe_ray_hits", hits_.size()}, .buffer = hits_.handle()});
}

graph::BufferHandle ProbeVolume::import_blend_terms(graph::Graph& g) const {
    return g.import_buffer({.desc = {"probe_blend_terms", blend_terms_.size()}, .buffer = blend_terms_.handle()});
}

graph::BufferHandle ProbeVolume::import_hit_weights(graph::Graph& g) const {
    return g.import_buffer({.desc = {"probe_hit_weights", weights_.size()}, .buffer = weights_.handle()});
}

graph::ImageHandle ProbeVolume::import_depth(graph::Graph& g) const {
    return g.import_image({.desc = {"probe_depth_moments", probe_depth_format, depth_.extent()},
                           .image = depth_.handle(),
                           .view = depth_.view(),
                           .initial = sampled_anywhere});
}

}  // namespace xilight::render
