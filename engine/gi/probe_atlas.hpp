// Where each probe's octahedral tile lies in an atlas image: tiles of n x n
// interior texels plus a one-texel border, probe i at column i % columns and
// row i / columns. The tile's place is shaders/probe_atlas.glsl's, included
// here as C++, so the shaders and the CPU place tiles alike.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

#define XILIGHT_PROBE_ATLAS_FUNCTION inline
namespace xilight::gi::shared {
using namespace glm;
#include "probe_atlas.glsl"
}  // namespace xilight::gi::shared
#undef XILIGHT_PROBE_ATLAS_FUNCTION

namespace xilight::gi {

struct AtlasLayout {
    std::uint32_t interior = 8;  // texels per side inside the border
    std::uint32_t columns = 1;
    std::uint32_t rows = 1;

    static AtlasLayout for_probes(std::uint32_t probes, std::uint32_t interior) {
        const auto columns = static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(probes))));
        return {interior, columns, (probes + columns - 1) / columns};
    }
    std::uint32_t tile() const { return interior + 2; }
    std::uint32_t width() const { return columns * tile(); }
    std::uint32_t height() const { return rows * tile(); }
    // The atlas texel of tile texel (x, y) of probe `probe` (0..tile()-1, border included).
    glm::uvec2 texel(std::uint32_t probe, std::uint32_t x, std::uint32_t y) const {
        return shared::probe_tile_origin(probe, columns, interior) + glm::uvec2(x, y);
    }
};

}  // namespace xilight::gi
