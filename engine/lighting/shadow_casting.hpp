// Whether a light can cast any shadow on a scene: a light that cannot gets no
// shadow maps and no shadow passes (docs/method.md, "A light that shadows
// nothing").
#pragma once

#include "scene/scene.hpp"

#include <cstdint>

namespace xilight::lighting {

enum class ShadowCasting {
    none,      // proven: no triangle stands between the light and a point it lights
    possible,  // some triangle may: the light needs its shadow maps
    unchecked  // too many triangle pairs to test (max_shadow_pair_tests): treated as possible
};

// The most (occluder, receiver) pairs one light's test visits before it gives up.
inline constexpr std::uint64_t max_shadow_pair_tests = std::uint64_t(1) << 24;

// A triangle A can shadow part of a triangle B only if a segment from a point
// of the light to a point of B crosses A. Neither happens, exactly, when
//   - B and the light lie on one side of A's plane (the segment never
//     reaches the plane), or
//   - A lies on the side of B's plane away from the light (the segment stays
//     on the light's side).
// The light's points are an area light's emitter corners (the segment's end
// on the emitter then lies in their hull), a punctual light's position (the
// corners of the cube around its ball, with a radius), or a directional
// light's direction as a point at infinity. A single-sided B
// that faces away from every point of the light, by its plane and its vertex
// normals, receives no direct light and is no receiver. Points within 1e-5
// of the scene's size of a plane count as on it, so that a mesh's
// neighbouring triangles do not shadow each other by rounding. The test is
// conservative: `none` is a proof, `possible` only says one pair failed both
// criteria. A convex room lit from inside, a plane under any light and a
// convex object with flat faces under a light are `none` (smooth normals
// light a sphere past its shadow terminator, where its shadow map darkens it).
ShadowCasting shadow_casting(const scene::Scene& scene, const scene::Light& light);

}  // namespace xilight::lighting
