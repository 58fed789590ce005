// What the loader uses when a file has no camera or no light, the far plane
// of a camera that has none, and framing: a camera placed so that the
// scene's bounds fill the view.
#pragma once

#include "scene/scene.hpp"

namespace xilight::scene {

// Where the default camera looks from, unit length, from the scene towards
// the camera, and its up. A model whose bounds are flat (one side under a
// tenth of the longest) is seen straight on, from the side its triangles face
// (their area-weighted normal), with +Y up, or -Z up when seen from above.
// Any other is seen from above and to the side (30 degrees up, 45 degrees
// around from +Z towards +X), the three-quarter view glTF viewers start with.
struct ViewSide {
    glm::vec3 towards_camera;
    glm::vec3 up;
};
ViewSide default_view_side(const Bounds& bounds, const std::vector<Primitive>& primitives);

// The part of the image's half width and half height that framing_camera
// leaves free on each side: 10% (5% of the image's width or height, which
// keeps a pixel and more free on images 20 pixels across).
inline constexpr float framing_margin = 0.1f;

// A camera looking along `forward` (unit) with `up` (not parallel to it)
// and a vertical field of view `yfov` (radians), aimed at the bounds' centre
// from the nearest distance at which every corner of `bounds` projects
// inside an image `aspect` = width / height with framing_margin to spare.
// Its planes bracket the bounds.
Camera framing_camera(const Bounds& bounds, glm::vec3 forward, glm::vec3 up, float yfov, float aspect);

// The same for an orthographic camera: the least ymag that holds every
// corner of `bounds` with framing_margin to spare, two bounding radii from
// the bounds' centre.
Camera framing_orthographic_camera(const Bounds& bounds, glm::vec3 forward, glm::vec3 up, float aspect);

// The view of default_view_side() with a 45 degree vertical field of view,
// framing the bounds for square images (xilight render and view frame it
// again for the image's aspect ratio: app/camera_options.hpp). is_default is set.
Camera default_camera(const Bounds& bounds, const std::vector<Primitive>& primitives);

// The lighting a glTF viewer gives a model that brings none: a white sun
// from above and in front of `camera` (from behind its right shoulder: 50
// degrees above the horizon, 15 degrees to the right of straight behind the
// camera, glTF's +Y up), so that the faces it sees are lit and differ, and a
// uniform sky (default_sky_radiance). The sun's irradiance, 2 W/m^2, with the
// sky's makes a white surface facing up reflect about 0.8 W/(sr m^2), which
// the default tone curve shows bright without clipping. Scale-free, so any
// model's size gets the same exposure. is_default is set.
Light default_sun(const Camera& camera);

// The default sky's radiance, W/(sr m^2): the indirect light's sky (and the
// background) of a scene lit by default_sun.
glm::vec3 default_sky_radiance();

// 1.1 times the distance from `position` to the farthest corner of `bounds`,
// and at least twice `znear`: every point of the scene lies before it.
float far_plane_for_bounds(const glm::vec3& position, float znear, const Bounds& bounds);

}  // namespace xilight::scene
