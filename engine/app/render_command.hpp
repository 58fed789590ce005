// `xilight render`: a scene file to an image, headless.
#pragma once

#include "image/display.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace xilight::app {

struct RenderOptions {
    std::filesystem::path scene;
    std::filesystem::path output;
    std::filesystem::path stats;  // empty: none
    std::filesystem::path dot;    // empty: none
    std::string format;           // of the image; empty: the output's extension
    std::string technique = "soft";
    std::string indirect = "probes";
    std::string sky;        // "R,G,B" or one value; empty: black
    std::string size = "800x800";
    std::string ambient;  // empty: derived from the scene
    std::string camera;                                     // --camera: an index or a name; empty: the first
    std::string camera_position, camera_target, camera_up;  // "x,y,z"; empty: the scene's camera
    bool fit = false;                                       // --fit: frame the scene's bounds
    scene::PoseRequest pose;                                // --time, --animation
    float fov = -1.0f;                                      // degrees; < 0: the scene camera's
    float orthographic = -1.0f;                             // half height in scene units; < 0: the scene camera's lens
    std::string light_position;                             // "x,y,z"; empty: the scene's
    render::RenderSettings settings;  // the option table's settings are set as they are parsed
    std::string device;
    bool validate = false;
    unsigned repeat = 1;
    float exposure = 0.0f;  // EV, 8-bit outputs only
    std::string tonemap;    // empty: khr-neutral for scenes without lights of their own, else none
    image::Display display;  // the two resolved against the scene (run_render)
};

// Adds the subcommand and its options to `app`; `options` receives the values.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// The options `render` shares with `view`: the scene, the technique and its
// parameters, image size, camera, light, device and validation.
void add_scene_options(CLI::App& command, RenderOptions& options);

// Turns the shared options' text into options.settings; the message of a bad
// value (exit_usage) on failure. The camera and light options need the scene
// too: choose_camera() and complete_placement() (camera_options.hpp).
std::optional<std::string> parse_scene_options(RenderOptions& options);

// What 8-bit outputs (and the viewer's window) show: --exposure, and
// --tonemap or the default curve for `scene`.
image::Display resolve_display(const RenderOptions& options, const scene::Scene& scene);

// Loads `file` in the pose `options` ask for, printing its warnings; exit_ok
// or the exit code of the failure (already reported on stderr).
int load_scene(const std::filesystem::path& file, scene::Scene& scene, const scene::LoadOptions& options = {});

// Runs it; returns the process exit code. Errors are printed as one line.
int run_render(RenderOptions& options);

}  // namespace xilight::app
