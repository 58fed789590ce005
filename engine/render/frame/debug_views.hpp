// The debug views: features that draw something other than the lit image
// into it (xilight render --show NAME,...; the viewer's checkboxes). This
// file's table is their one list: the command line's names and help, the
// renderer's checks, the viewer's panel and the frame read it, so a new view
// is its own files and one row of debug_views.cpp.
#pragma once

#include "render/frame/feature.hpp"
#include "render/samplers.hpp"
#include "render/settings.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace xilight::render {

// What a view is made from. It reads the ShadedImage on the blackboard and
// puts the image it drew in its place.
struct DebugViewInputs {
    const RenderSettings& settings;
    FrameSamplers samplers;
    // The last pass that draws into the radiance: with multisampling, it
    // resolves it (ShadedImage::multisampled).
    bool resolves;
};

struct DebugView {
    const char* name;   // as --show spells it
    const char* help;   // what it draws, for --help and the panel's tooltip
    bool needs_probes;  // drawn only in frames with Indirect::probes (the viewer keeps it chosen across modes)
    std::unique_ptr<FrameFeature> (*make)(const DebugViewInputs&);
};

// Every view, in the order the frame draws them: one that replaces the image
// comes before those that draw over it.
std::span<const DebugView> debug_views();

// The view called `name`, or none.
const DebugView* find_debug_view(std::string_view name);

// Why `show` cannot be shown: a name that is no view's ("show: ..."), or none.
std::optional<std::string> show_problem(const std::vector<std::string>& show);

// The views of `show` that a frame with (or without) probes draws, in the table's order.
std::vector<const DebugView*> views_drawn(const std::vector<std::string>& show, bool probes);

// `show` as --show spells it: the table's order, each view once.
std::string show_text(const std::vector<std::string>& show);

}  // namespace xilight::render
