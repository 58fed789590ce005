// `xilight view`: the scene in a window, with live controls (docs/viewer.md).
#pragma once

#include "app/render_command.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace xilight::app {

struct ViewOptions {
    RenderOptions render;                // the options shared with `render`; --size is the window's
    std::uint64_t frames = 0;            // 0: until the window closes
    std::filesystem::path screenshot;
    std::filesystem::path script;
    std::filesystem::path shaders;       // empty: the source tree's shaders/ when it exists
    bool no_hot_reload = false;
    std::string swapchain = "srgb";
    unsigned frames_in_flight = 2;
    bool play = false;                   // play the animation from the start
};

CLI::App* add_view_command(CLI::App& app, ViewOptions& options);
int run_view(ViewOptions& options);

}  // namespace xilight::app
