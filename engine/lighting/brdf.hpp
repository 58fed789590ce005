// The glTF 2.0 metallic-roughness BRDF for C++: shaders/brdf.glsl itself,
// compiled as C++ with GLM's GLSL-like types. There is one source of truth:
// the forward shader and the engine's CPU code (and the unit tests that check
// the formulas, tests/unit/lighting/test_brdf.cpp) run the same lines, so a
// change to the shading cannot make the shader and its tests disagree.
//
// brdf.glsl sticks to what GLSL and GLM spell alike (see its header). Here it
// is included inside xilight::shading with `using namespace glm`, so its
// vec3, dot, mix, sqrt ... are GLM's, and its functions are declared inline
// (XILIGHT_BRDF_FUNCTION) so that several files may include this header:
//   xilight::shading::gltf_brdf(base_color, metallic, roughness, n, l, v)
//   xilight::shading::gltf_ambient_specular(f0, roughness, n_dot_v)
//   xilight::shading::gltf_diffuse_color(base_color, metallic)
//   xilight::shading::gltf_f0(base_color, metallic)
// The include path needs the repository's shaders/ folder, which
// xilight::lighting exports (engine/lighting/CMakeLists.txt).
#pragma once

#include <glm/glm.hpp>

#define XILIGHT_BRDF_FUNCTION inline

namespace xilight::shading {
using namespace glm;
#include "brdf.glsl"
}  // namespace xilight::shading

// The file's macros are for its own lines; keep them out of C++ code.
#undef XILIGHT_BRDF_FUNCTION
#undef XILIGHT_BRDF_PI
#undef XILIGHT_BRDF_MIN_ALPHA
