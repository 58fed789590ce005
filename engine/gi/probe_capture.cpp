#include "gi/probe_capture.hpp"

#include "gi/octahedral.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

namespace xilight::gi {
namespace {

// A ray that hits back faces this often started inside geometry (DDGI's threshold).
constexpr float inside_fraction = 0.25f;
// Probes closer than this (in minimum spacings) to a surface are moved off it.
constexpr float too_close = 0.05f;
constexpr int relocation_steps = 4;

struct Traced {
    std::vector<ProbeRayHit> hits;
    std::uint32_t back_faces = 0;
    float nearest_front = std::numeric_limits<float>::infinity();
    float nearest_back = std::numeric_limits<float>::infinity();
    glm::vec3 to_nearest_front{0.0f}, to_nearest_back{0.0f};
};

struct Tracer {
    const Bvh& bvh;
    const std::vector<SurfaceInfo>& surfaces;
    const std::vector<glm::vec3>& directions;
    float max_distance;

    Traced trace(glm::vec3 from) const {
        Traced t;
        t.hits.resize(directions.size());
        for (std::size_t r = 0; r < directions.size(); ++r) {
            const glm::vec3 d = directions[r];
            const Hit hit = bvh.closest(from, d);
            ProbeRayHit& out = t.hits[r];
            if (!hit.hit()) {
                out = {glm::vec4(from + d * max_distance, -1.0f), glm::vec4(-d, 1.0f), glm::vec4(0.0f), glm::vec4(0.0f)};
                continue;
            }
            const SurfaceInfo& s = surfaces[hit.id];
            glm::vec3 n = (1.0f - hit.u - hit.v) * s.normals[0] + hit.u * s.normals[1] + hit.v * s.normals[2];
            n = glm::length(n) > 0.0f ? glm::normalize(n) : -d;
            const bool seen = hit.front || s.double_sided;
            if (!hit.front) n = -n;  // the side the ray came from
            if (glm::dot(n, d) > 0.0f) n = glm::normalize(n - 2.0f * glm::dot(n, d) * d);  // shading normal facing away
            out = {glm::vec4(from + d * hit.distance, std::min(hit.distance, max_distance)), glm::vec4(n, seen ? 1.0f : 0.0f),
                   glm::vec4(s.albedo, 0.0f), glm::vec4(seen ? s.emission : glm::vec3(0.0f), 0.0f)};
            if (!seen) {
                ++t.back_faces;
                if (hit.distance < t.nearest_back) {
                    t.nearest_back = hit.distance;
                    t.to_nearest_back = d;
                }
            } else if (hit.distance < t.nearest_front) {
                t.nearest_front = hit.distance;
                t.to_nearest_front = d;
            }
        }
        return t;
    }
};

// Moves a probe that sits inside geometry (many back faces) past the nearest
// back face, or one too close to a surface away from it, staying within 45% of
// a cell of its grid position; returns what it sees from where it ends up.
Traced place(const Tracer& tracer, const ProbeGrid& grid, glm::vec3 home, glm::vec3& position, bool& moved) {
    const float step = too_close * grid.min_spacing();
    glm::vec3 offset(0.0f);
    Traced seen = tracer.trace(home);
    moved = false;
    for (int i = 0; i < relocation_steps; ++i) {
        glm::vec3 next = offset;
        const float rays = static_cast<float>(tracer.directions.size());
        if (static_cast<float>(seen.back_faces) > inside_fraction * rays) {
            next += seen.to_nearest_back * (seen.nearest_back + step);
        } else if (seen.nearest_front < step) {
            next -= seen.to_nearest_front * (step - seen.nearest_front);
        } else {
            break;
        }
        if (glm::any(glm::greaterThan(glm::abs(next), 0.45f * grid.spacing))) break;
        offset = next;
        seen = tracer.trace(home + offset);
        moved = true;
    }
    position = home + offset;
    return seen;
}

}  // namespace

ProbeCapture capture_probes(const SceneBvh& scene, const ProbeGrid& grid, std::uint32_t rays) {
    if (rays < 16 || rays > 1024) throw std::invalid_argument("rays per probe must be between 16 and 1024");
    ProbeCapture capture;
    capture.grid = grid;
    capture.directions = sphere_directions(rays);
    // Beyond the probes' own neighbourhood, distances only need to read "far".
    capture.max_distance = 2.0f * glm::length(grid.spacing);
    const Tracer tracer{scene.bvh, scene.surfaces, capture.directions, capture.max_distance};

    const std::uint32_t probes = grid.probe_count();
    capture.probes.resize(probes);
    capture.hits.resize(std::size_t{probes} * rays);
    std::vector<char> moved(probes, 0);
    // Probes are independent: threads take them in turn, each result in its own slot.
    std::atomic<std::uint32_t> next{0};
    auto work = [&] {
        for (std::uint32_t p = next++; p < probes; p = next++) {
            glm::vec3 position;
            bool relocated = false;
            const Traced seen = place(tracer, grid, grid.position(grid.cell(p)), position, relocated);
            const bool inside = static_cast<float>(seen.back_faces) > inside_fraction * static_cast<float>(rays);
            // Shading points lie in the cells around a probe: a probe with no
            // surface that close is never interpolated.
            const bool near_surface = seen.nearest_front < glm::length(grid.spacing);
            capture.probes[p] = glm::vec4(position, !inside && near_surface ? 1.0f : 0.0f);
            std::copy(seen.hits.begin(), seen.hits.end(), capture.hits.begin() + std::size_t{p} * rays);
            moved[p] = relocated;
        }
    };
    const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 16u);
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (std::uint32_t p = 0; p < probes; ++p) {
        capture.active += capture.probes[p].w > 0.0f ? 1 : 0;
        capture.relocated += moved[p] ? 1 : 0;
    }
    return capture;
}

}  // namespace xilight::gi
