#include "render/frame/probe_uniforms.hpp"

#include "render/probe_volume.hpp"

namespace xilight::render {

ProbeUniforms make_probe_uniforms(const ProbeVolume& probes, const RenderSettings& settings) {
    const gi::ProbeGrid& grid = probes.grid();
    const gi::AtlasLayout& atlas = probes.irradiance_layout();
    ProbeUniforms u{};
    u.sky = glm::vec4(settings.sky, 0.0f);
    u.origin = glm::vec4(grid.origin, 0.0f);
    u.spacing = glm::vec4(grid.spacing, probe_bias * grid.min_spacing());
    u.counts = glm::uvec4(grid.counts, probes.rays());
    u.atlas = glm::uvec4(atlas.columns, atlas.interior, 0u, grid.probe_count());
    u.atlas_size = glm::vec4(atlas.width(), atlas.height(), 0.0f, 0.0f);
    u.convergence = glm::vec4(settings.probes.tolerance, static_cast<float>(probes.max_updates()), 0.0f, 0.0f);
    u.image_size = glm::vec4(settings.size.x, settings.size.y, 0.0f, 0.0f);
    return u;
}

}  // namespace xilight::render
