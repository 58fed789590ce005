// bench_shadow_casting: the start-up cost of proving that a light shadows
// nothing (lighting/shadow_casting.hpp), in its worst case: a plane of N
// triangles under a point light, where every (occluder, receiver) pair is
// tested before the answer `none` is known. N = 256, 1024 and 4096 (4096^2 =
// 2^24 pairs, the most a light's test visits; larger scenes are not checked).
// Each number is the median of --repeats runs (default 11), timed with
// std::chrono::steady_clock.
//   bench_shadow_casting [--repeats N]
#include "lighting/shadow_casting.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using namespace xilight;

// A plane of `columns` x `rows` unit quads at y = 0, facing up.
scene::Scene tiled_plane(int columns, int rows) {
    scene::Scene s;
    s.materials = {scene::Material{}};
    for (int x = 0; x < columns; ++x) {
        for (int z = 0; z < rows; ++z) {
            scene::Primitive p;
            const float x0 = float(x), x1 = float(x + 1), z0 = float(z), z1 = float(z + 1);
            for (const glm::vec3& corner : {glm::vec3(x0, 0, z1), glm::vec3(x1, 0, z1), glm::vec3(x1, 0, z0),
                                            glm::vec3(x0, 0, z0)}) {
                p.vertices.push_back({.position = corner, .normal = {0.0f, 1.0f, 0.0f}});
            }
            p.indices = {0, 1, 2, 0, 2, 3};
            s.primitives.push_back(std::move(p));
        }
    }
    s.bounds = {{0.0f, 0.0f, 0.0f}, {float(columns), 0.0f, float(rows)}};
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 11;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: bench_shadow_casting [--repeats N]\n");
            return 64;
        }
    }
    scene::Light light;
    light.type = scene::LightType::point;
    light.position = {10.0f, 5.0f, 10.0f};
    for (const auto& [columns, rows] : {std::pair{16, 8}, std::pair{32, 16}, std::pair{64, 32}}) {
        const scene::Scene plane = tiled_plane(columns, rows);
        std::vector<double> ms;
        for (int r = 0; r < repeats; ++r) {
            const auto start = std::chrono::steady_clock::now();
            if (lighting::shadow_casting(plane, light) != lighting::ShadowCasting::none) {
                std::fprintf(stderr, "bench_shadow_casting: a plane must shadow nothing\n");
                return 1;
            }
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
        std::printf("%5d triangles: %8.2f ms (median of %d)\n", 2 * columns * rows, ms[ms.size() / 2], repeats);
    }
    return 0;
}
