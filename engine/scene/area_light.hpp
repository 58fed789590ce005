// An emissive primitive as an area light.
#pragma once

#include "scene/scene.hpp"

#include <string>

namespace xilight::scene {

// The light's triangles are the primitive's, in index order (counter-clockwise
// seen from the side their normals face, which is the emitting side); position
// is the area-weighted centroid, direction the area-weighted unit normal (the
// largest triangle's normal when they cancel out, as on a closed emitter),
// color the material's radiance, emitter `index`, the primitive's in
// Scene::primitives. `primitive` must have at least one triangle.
Light make_area_light(const Primitive& primitive, std::size_t index, const Material& material, std::string name);

}  // namespace xilight::scene
