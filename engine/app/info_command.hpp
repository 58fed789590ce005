// `xilight info SCENE`: what a glTF file holds, as xilight reads it (cameras,
// lights, materials, extensions, animations, triangles), without a GPU.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>

namespace xilight::app {

struct InfoOptions {
    std::filesystem::path scene;
};

CLI::App* add_info_command(CLI::App& app, InfoOptions& options);
int run_info(const InfoOptions& options);

}  // namespace xilight::app
