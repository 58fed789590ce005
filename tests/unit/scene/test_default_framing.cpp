// The default camera of a file without one (scene_defaults.hpp), framed for
// the image's aspect ratio as `render` frames it (app/camera_options.cpp):
// every vertex of every Khronos sample model of Debian's assimp-testmodels
// lands inside a 400x800, 800x400 and 800x800 image with a margin on all four
// sides (issue 27).
#include "scene/camera.hpp"
#include "scene/scene.hpp"
#include "scene/scene_defaults.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>

namespace xilight::scene {
namespace {

const std::filesystem::path samples = "/usr/share/assimp/models/glTF2";

// The margin each side keeps, as a fraction of the image's width or height.
constexpr float minimum_margin = 0.04f;

std::vector<std::filesystem::path> sample_files() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(samples)) {
        const auto extension = entry.path().extension();
        if (entry.is_regular_file() && (extension == ".gltf" || extension == ".glb")) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(DefaultFraming, EverySampleModelKeepsAMarginOnAllFourSides) {
    ASSERT_TRUE(std::filesystem::is_directory(samples)) << samples << " is missing (bash scripts/install-deps.sh installs assimp-testmodels)";
    int framed = 0;
    for (const auto& file : sample_files()) {
        Scene scene;
        try {
            scene = load_gltf(file);
        } catch (const SceneError&) {
            continue;  // cli_khronos_samples checks the failures' messages
        }
        if (!scene.camera.is_default) continue;
        for (const glm::uvec2 size : {glm::uvec2(400, 800), glm::uvec2(800, 400), glm::uvec2(800, 800)}) {
            const glm::vec2 image(size);
            const Camera camera =
                framing_camera(scene.bounds, scene.camera.forward, scene.camera.up, scene.camera.yfov, image.x / image.y);
            glm::vec2 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
            for (const Primitive& p : scene.primitives) {
                for (const Vertex& v : p.vertices) {
                    const glm::vec2 pixel = project_to_pixel(camera, size, v.position);
                    low = glm::min(low, pixel);
                    high = glm::max(high, pixel);
                }
            }
            const glm::vec2 margin_low = low / image, margin_high = (image - high) / image;
            const float margin = std::min({margin_low.x, margin_low.y, margin_high.x, margin_high.y});
            EXPECT_GE(margin, minimum_margin) << file.lexically_relative(samples) << " at " << size.x << "x" << size.y
                                              << ": margins left " << margin_low.x << ", top " << margin_low.y
                                              << ", right " << margin_high.x << ", bottom " << margin_high.y;
        }
        ++framed;
    }
    EXPECT_GE(framed, 20) << "20 of the sample models that load have no camera";
}

}  // namespace
}  // namespace xilight::scene
