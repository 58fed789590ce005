#include "gi/depth_moments.hpp"

#include "gi/octahedral.hpp"

#include <cmath>

namespace xilight::gi {
namespace {

struct Weight {
    std::uint32_t ray;
    float weight;
};

// The rays that count for each interior texel, with their lobe weights: the
// same for every probe, since every probe traces the same directions.
std::vector<std::vector<Weight>> lobe_weights(const std::vector<glm::vec3>& directions, std::uint32_t n) {
    std::vector<std::vector<Weight>> table(std::size_t{n} * n);
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            const glm::vec3 texel = texel_direction(x, y, n);
            auto& list = table[std::size_t{y} * n + x];
            std::uint32_t nearest = 0;
            float best = -2.0f;
            for (std::uint32_t r = 0; r < directions.size(); ++r) {
                const float c = glm::dot(texel, directions[r]);
                if (c > best) {
                    best = c;
                    nearest = r;
                }
                const float w = c > 0.0f ? std::pow(c, depth_lobe_exponent) : 0.0f;
                if (w > 1e-4f) list.push_back({r, w});
            }
            if (list.empty()) list.push_back({nearest, 1.0f});  // few rays: the nearest one alone
        }
    }
    return table;
}

}  // namespace

DepthMoments depth_moments(const ProbeCapture& capture, std::uint32_t n) {
    const std::uint32_t probes = capture.grid.probe_count();
    const auto rays = static_cast<std::uint32_t>(capture.directions.size());
    DepthMoments out{AtlasLayout::for_probes(probes, n), {}};
    const AtlasLayout& layout = out.layout;
    out.texels.assign(std::size_t{layout.width()} * layout.height(), glm::vec2(0.0f));
    const auto table = lobe_weights(capture.directions, n);
    auto at = [&](std::uint32_t probe, std::uint32_t x, std::uint32_t y) -> glm::vec2& {
        const glm::uvec2 t = layout.texel(probe, x, y);
        return out.texels[std::size_t{t.y} * layout.width() + t.x];
    };
    for (std::uint32_t p = 0; p < probes; ++p) {
        const ProbeRayHit* hits = &capture.hits[std::size_t{p} * rays];
        for (std::uint32_t y = 0; y < n; ++y) {
            for (std::uint32_t x = 0; x < n; ++x) {
                glm::dvec2 sum(0.0);
                double total = 0.0;
                for (const Weight& w : table[std::size_t{y} * n + x]) {
                    const float d = hits[w.ray].position.w < 0.0f ? capture.max_distance
                                                                  : std::min(hits[w.ray].position.w, capture.max_distance);
                    sum += static_cast<double>(w.weight) * glm::dvec2(d, static_cast<double>(d) * d);
                    total += w.weight;
                }
                at(p, x + 1, y + 1) = glm::vec2(sum / total);
            }
        }
        for (std::uint32_t y = 0; y < n + 2; ++y) {
            for (std::uint32_t x = 0; x < n + 2; ++x) {
                if (x > 0 && y > 0 && x <= n && y <= n) continue;
                const glm::uvec2 source = border_source(x, y, n);
                at(p, x, y) = at(p, source.x, source.y);
            }
        }
    }
    return out;
}

}  // namespace xilight::gi
