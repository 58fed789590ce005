// Paths and checks shared by the scene tests.
#pragma once

#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace xilight::scene::test {

inline std::filesystem::path source_dir() { return XILIGHT_SOURCE_DIR; }
inline std::filesystem::path data_file(const std::string& name) { return source_dir() / "tests/data/gltf" / name; }

inline void expect_near(glm::vec3 actual, glm::vec3 expected, float within = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, within);
    EXPECT_NEAR(actual.y, expected.y, within);
    EXPECT_NEAR(actual.z, expected.z, within);
}

inline bool has_warning(const Scene& scene, const std::string& text) {
    return std::any_of(scene.warnings.begin(), scene.warnings.end(),
                       [&](const std::string& warning) { return warning.find(text) != std::string::npos; });
}

inline std::string all_warnings(const Scene& scene) {
    std::string joined;
    for (const auto& warning : scene.warnings) joined += warning + "\n";
    return joined;
}

// Loading `file` throws a one-line SceneError that starts with the file's path
// and mentions each of `fragments`.
inline void expect_scene_error(const std::filesystem::path& file, const std::vector<std::string>& fragments) {
    try {
        load_gltf(file);
        ADD_FAILURE() << "loading " << file << " did not throw";
    } catch (const SceneError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        for (const auto& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
}

}  // namespace xilight::scene::test
