// Where each probe's octahedral tile lies in an atlas image: tiles of n x n
// interior texels plus a one-texel border, probe i at column i % columns and
// row i / columns. The GLSL twin is in shaders/probes.glsl.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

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
        return {(probe % columns) * tile() + x, (probe / columns) * tile() + y};
    }
};

}  // namespace xilight::gi
