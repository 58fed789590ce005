// What `render` says about a frame: a summary for the progress line, and
// with -v the settings as the renderer completed them and the GPU timings.
#pragma once

#include "render/renderer.hpp"

#include <string>

namespace xilight::app {

// "800x800, seed, N = 36" (and "x3" for --repeat 3).
std::string rendering_summary(const render::Renderer& renderer, unsigned repeat);

// With -v: the completed settings, the camera and each pass's GPU milliseconds.
void report_render(const render::Renderer& renderer, const render::FrameResult& frame);

}  // namespace xilight::app
