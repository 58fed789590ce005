#include "gi/probe_weights.hpp"

#include "gi/octahedral.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace xilight::gi {

glm::vec2 sample_depth(const DepthMoments& depth, std::uint32_t probe, glm::vec3 d) {
    const AtlasLayout& layout = depth.layout;
    const glm::uvec2 corner = layout.texel(probe, 0, 0);
    const glm::vec2 texel = glm::vec2(corner) + 1.0f + (octahedral_encode(d) * 0.5f + 0.5f) *
                                                           static_cast<float>(layout.interior);
    // Texel centres sit at +0.5, as the GPU samples them.
    const glm::vec2 at = texel - 0.5f;
    const glm::vec2 base = glm::floor(at);
    const glm::vec2 f = at - base;
    auto fetch = [&](int x, int y) {
        x = std::clamp(x, 0, static_cast<int>(layout.width()) - 1);
        y = std::clamp(y, 0, static_cast<int>(layout.height()) - 1);
        return depth.texels[static_cast<std::size_t>(y) * layout.width() + static_cast<std::size_t>(x)];
    };
    const int x = static_cast<int>(base.x), y = static_cast<int>(base.y);
    return glm::mix(glm::mix(fetch(x, y), fetch(x + 1, y), f.x), glm::mix(fetch(x, y + 1), fetch(x + 1, y + 1), f.x), f.y);
}

ProbeWeights probe_weights(const ProbeCapture& capture, const DepthMoments& depth, glm::vec3 p, glm::vec3 n,
                           glm::vec3 v, float bias) {
    const ProbeGrid& grid = capture.grid;
    const glm::vec3 biased = p + (0.2f * n + 0.8f * v) * bias;
    const glm::vec3 at = (biased - grid.origin) / grid.spacing;
    const glm::ivec3 last = glm::ivec3(grid.counts) - 1;
    const glm::ivec3 base = glm::clamp(glm::ivec3(glm::floor(at)), glm::ivec3(0), glm::max(last - 1, glm::ivec3(0)));
    const glm::vec3 alpha = glm::clamp(at - glm::vec3(base), 0.0f, 1.0f);
    ProbeWeights out;
    float total = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::ivec3 offset(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        const std::uint32_t index = grid.index(glm::uvec3(glm::min(base + offset, last)));
        out.probes[i] = index;
        const glm::vec4 probe = capture.probes[index];
        if (probe.w == 0.0f) continue;
        const glm::vec3 to_probe = glm::normalize(glm::vec3(probe) - p);
        const float wrap = (glm::dot(to_probe, n) + 1.0f) * 0.5f;
        float weight = wrap * wrap + 0.2f;
        const glm::vec3 from_probe = biased - glm::vec3(probe);
        const float distance = glm::length(from_probe);
        const glm::vec2 moments = sample_depth(depth, index, from_probe / std::max(distance, 1e-30f));
        if (distance > moments.x) {
            const float variance = std::abs(moments.y - moments.x * moments.x);
            const float excess = distance - moments.x;
            const float visible = variance / (variance + excess * excess);
            weight *= std::max(visible * visible * visible, 0.05f);
        }
        weight = std::max(weight, 1e-6f);
        constexpr float crush = 0.2f;
        if (weight < crush) weight *= weight * weight / (crush * crush);
        const glm::vec3 trilinear = glm::mix(1.0f - alpha, alpha, glm::vec3(offset));
        weight *= trilinear.x * trilinear.y * trilinear.z;
        out.weights[i] = weight;
        total += weight;
    }
    for (float& w : out.weights) w = total > 0.0f ? w / total : 0.0f;
    return out;
}

std::vector<ProbeWeights> hit_weights(const ProbeCapture& capture, const DepthMoments& depth, float bias) {
    const std::size_t rays = capture.directions.size();
    std::vector<ProbeWeights> out(capture.hits.size());
    const auto probes = static_cast<std::uint32_t>(capture.probes.size());
    std::atomic<std::uint32_t> next{0};
    auto work = [&] {
        for (std::uint32_t p = next++; p < probes; p = next++) {
            if (capture.probes[p].w == 0.0f) continue;
            const glm::vec3 origin(capture.probes[p]);
            for (std::size_t r = 0; r < rays; ++r) {
                const ProbeRayHit& hit = capture.hits[p * rays + r];
                if (hit.position.w < 0.0f || hit.normal.w == 0.0f) continue;
                const glm::vec3 x(hit.position);
                out[p * rays + r] = probe_weights(capture, depth, x, glm::vec3(hit.normal), glm::normalize(origin - x), bias);
            }
        }
    };
    const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 16u);
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return out;
}

}  // namespace xilight::gi
