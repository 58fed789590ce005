// Internal to the glTF loader: the summary of a parsed document that
// `xilight info` prints beside the scene (scene.hpp's FileContents).
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/scene.hpp"

namespace xilight::scene::gltf {

FileContents file_contents(const LoadContext& context);

}  // namespace xilight::scene::gltf
