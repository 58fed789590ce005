#include "gi/probe_weights.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace xilight::gi {
namespace {

struct Candidate {
    std::uint32_t probe;
    float weight;  // tent x back-face term; 0 for probes switched off
    bool seen;
};

// The probes of the block `width` wide (2: the cell; 4: the cell and the ring
// around it) around grid coordinates `at`, weighted by a tent `width / 2`
// cells wide on each axis, and whether `from` sees each.
std::vector<Candidate> candidates(const ProbeCapture& capture, const Bvh& scene, glm::vec3 from, glm::vec3 at,
                                  glm::ivec3 base, int width, glm::vec3 p, glm::vec3 n) {
    const ProbeGrid& grid = capture.grid;
    const glm::ivec3 last = glm::ivec3(grid.counts) - 1;
    const float reach = static_cast<float>(width) * 0.5f;
    const int first = 1 - width / 2;
    std::vector<Candidate> out;
    for (int i = 0; i < width * width * width; ++i) {
        const glm::ivec3 cell = base + first + glm::ivec3(i % width, (i / width) % width, i / (width * width));
        if (glm::any(glm::lessThan(cell, glm::ivec3(0))) || glm::any(glm::greaterThan(cell, last))) continue;
        const glm::vec3 tent = glm::max(1.0f - glm::abs(at - glm::vec3(cell)) / reach, 0.0f);
        const std::uint32_t index = grid.index(glm::uvec3(cell));
        const glm::vec4 probe = capture.probes[index];
        float weight = tent.x * tent.y * tent.z;
        if (probe.w == 0.0f || weight == 0.0f) {
            if (width == 2) out.push_back({index, 0.0f, false});  // the cell's eight keep their slots
            continue;
        }
        // A probe behind the surface sees its other side: weigh it down, never to zero.
        const float wrap = (glm::dot(glm::normalize(glm::vec3(probe) - p), n) + 1.0f) * 0.5f;
        weight *= wrap * wrap + 0.2f;
        out.push_back({index, weight, !scene.blocked(from, glm::vec3(probe))});
    }
    return out;
}

// Up to eight of `c`, the heaviest, normalised; only the visible ones when `seen_only`.
bool normalised(std::vector<Candidate> c, bool seen_only, ProbeWeights& out) {
    if (seen_only) std::erase_if(c, [](const Candidate& x) { return !x.seen; });
    std::stable_sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.weight > b.weight; });
    if (c.size() > 8) c.resize(8);
    float total = 0.0f;
    for (const Candidate& x : c) total += x.weight;
    if (!(total > 0.0f)) return false;
    out = {};
    for (std::size_t i = 0; i < c.size(); ++i) {
        out.probes[i] = c[i].probe;
        out.weights[i] = c[i].weight / total;
    }
    return true;
}

}  // namespace

ProbeWeights probe_weights(const ProbeCapture& capture, const Bvh& scene, glm::vec3 p, glm::vec3 n, glm::vec3 v,
                           float reach, float bias) {
    const ProbeGrid& grid = capture.grid;
    // Off the surface, mostly towards the viewer, along a path the viewer sees
    // (so never through a wall), so that the point does not hide itself.
    const glm::vec3 from = p + (0.2f * n + 0.8f * v) * std::min(bias, 0.5f * reach);
    const glm::ivec3 last = glm::ivec3(grid.counts) - 1;
    const glm::vec3 unclamped = (from - grid.origin) / grid.spacing;
    const glm::ivec3 base = glm::clamp(glm::ivec3(glm::floor(unclamped)), glm::ivec3(0), glm::max(last - 1, glm::ivec3(0)));
    const glm::vec3 at = glm::clamp(unclamped, glm::vec3(0.0f), glm::vec3(last));
    const std::vector<Candidate> cell = candidates(capture, scene, from, at, base, 2, p, n);
    float all = 0.0f, seen = 0.0f;
    for (const Candidate& c : cell) {
        all += c.weight;
        seen += c.seen ? c.weight : 0.0f;
    }
    ProbeWeights out;
    if (all > 0.0f && visible_share(seen / all) == 1.0f && normalised(cell, true, out)) return out;
    if (normalised(candidates(capture, scene, from, at, base, 4, p, n), true, out)) return out;
    if (normalised(cell, false, out)) return out;
    return {};
}

std::vector<ProbeWeights> hit_weights(const ProbeCapture& capture, const Bvh& scene, float bias) {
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
                const float reach = glm::length(origin - x);
                out[p * rays + r] = probe_weights(capture, scene, x, glm::vec3(hit.normal), (origin - x) / reach, reach, bias);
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
