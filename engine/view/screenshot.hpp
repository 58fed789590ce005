// Screenshots: the viewer's current image rendered again through the
// readback path that `xilight render` uses, at the window's size, with the
// same settings, camera and light, so that it is the very image the saved
// command line makes (bit for bit, with the built-in shaders).
#pragma once

#include "gpu/context.hpp"
#include "image/display.hpp"
#include "render/pipelines.hpp"
#include "render/settings.hpp"
#include "scene/scene.hpp"

#include <filesystem>

namespace xilight::view {

struct Screenshot {
    std::filesystem::path image;         // PNG or EXR, by its extension
    std::filesystem::path command_file;  // the same name with .sh: the `xilight render` line
};

// A PNG shows the frame through `display`, as the window does.
Screenshot save_screenshot(const gpu::Context& context, const scene::Scene& scene,
                           const std::filesystem::path& scene_file, const render::RenderSettings& settings,
                           const image::Display& display, const render::ShaderCode& shaders,
                           const std::filesystem::path& file);

}  // namespace xilight::view
