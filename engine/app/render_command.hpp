// `xilight render`: a scene file to an image, headless.
#pragma once

#include "render/settings.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace xilight::app {

struct RenderOptions {
    std::filesystem::path scene;
    std::filesystem::path output;
    std::filesystem::path stats;  // empty: none
    std::filesystem::path dot;    // empty: none
    std::string technique = "seed";
    std::string size = "800x800";
    std::string ambient;  // empty: derived from the scene
    render::RenderSettings settings;
    float radius = -1.0f;  // < 0: default
    std::string device;
    bool validate = false;
    unsigned repeat = 1;
};

// Adds the subcommand and its options to `app`; `options` receives the values.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// Runs it; returns the process exit code. Errors are printed as one line.
int run_render(RenderOptions& options);

}  // namespace xilight::app
