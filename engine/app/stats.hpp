// The --stats JSON: settings, device, per-pass GPU milliseconds.
#pragma once

#include "app/render_command.hpp"
#include "gpu/context.hpp"
#include "render/renderer.hpp"

#include <string>

namespace xilight::app {

std::string stats_json(const RenderOptions& options, const gpu::Context& context, const render::Renderer& renderer,
                       const render::FrameResult& frame);

}  // namespace xilight::app
