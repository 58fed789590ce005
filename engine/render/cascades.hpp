// Cascaded shadow maps for a directional light (docs/method.md). One
// orthographic map over the whole scene gives a small part of it that the
// camera sees close up a few texels: a unit box on a ground 200 across
// casts a shadow 5 texels wide. Cascades cut the depth range in which the
// camera sees surfaces into slices, nearest the smallest, and give each
// slice a square map around the surfaces it holds, as seen from the light;
// a last layer keeps the whole scene, for the points no cascade holds (the
// probes' rays reach everywhere).
#pragma once

#include "render/light_view.hpp"
#include "scene/scene.hpp"

#include <cstdint>

namespace xilight::render {

// Slices of the camera's depth range, each with its own layer.
inline constexpr std::uint32_t view_cascades = 3;

// A directional light's view over the whole scene (fit_light_view), as
// cascades for `camera`: view_cascades layers and the whole scene's, each
// map_size / 2 texels across (the texels of one map in all, as a cube's
// faces), where the nearest cascade's square is at most a quarter of the
// whole scene's side, so that its texels are at least twice as fine as
// the one map's. Otherwise `whole` unchanged: a scene seen whole gains
// nothing from cascades.
LightView cascaded(LightView whole, const scene::Scene& scene, const scene::Camera& camera, float aspect);

// Fits a cascaded view's cascades to `camera` (the viewer's camera moved).
// The slices follow Zhang et al.'s practical split, a blend of logarithmic
// and uniform splits of the range between the nearest and farthest surface
// the camera sees. Each square is snapped to its own texel grid, so that
// it slides by whole texels as the camera moves. The layers stay as many.
void fit_cascades(LightView& view, const scene::Scene& scene, const scene::Camera& camera, float aspect);

}  // namespace xilight::render
