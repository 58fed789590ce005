// Internal to the glTF loader: KHR_draco_mesh_compression, with Debian's
// libdraco. A compressed primitive's accessors have no buffer view, which
// tinygltf refuses; so before tinygltf reads the document, each such accessor
// is pointed at its primitive's compressed buffer view (the accessors are
// never read: the loader decodes the mesh instead).
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/world_primitive.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace xilight::scene::gltf {

inline constexpr const char* draco_extension = "KHR_draco_mesh_compression";

// Gives every accessor of a compressed primitive that lacks a buffer view
// the primitive's; false when there was none to place.
bool place_draco_accessors(nlohmann::json& document);

// The triangles of a primitive whose extension value is `draco`: its
// compressed attributes (POSITION, NORMAL, TEXCOORD_0/1, COLOR_0, TANGENT)
// and faces, decoded. Throws, naming `where`, for a mesh that cannot be decoded.
LocalTriangles decode_draco_primitive(const LoadContext& context, const tinygltf::Value& draco, const std::string& where);

}  // namespace xilight::scene::gltf
