// Internal to the glTF loader: KHR_draco_mesh_compression, with Debian's
// libdraco. A compressed primitive's accessors have no buffer view, which
// tinygltf refuses; so before tinygltf reads the document, each such accessor
// is pointed at its primitive's compressed buffer view (the accessors are
// never read: the loader decodes the mesh instead).
#pragma once

#include "scene/gltf_context.hpp"
#include "scene/world_primitive.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace xilight::scene::gltf {

inline constexpr const char* draco_extension = "KHR_draco_mesh_compression";

// The file's bytes (a .gltf's JSON, or a whole .glb) with every accessor of a
// compressed primitive that lacks a buffer view given the primitive's; none
// when the document has no compressed primitive. `document` is the bytes'
// JSON, parsed once by the caller.
std::optional<std::vector<unsigned char>> with_draco_accessors_placed(std::span<const unsigned char> bytes, bool glb,
                                                                      const nlohmann::json& document);

// The triangles of a primitive whose extension value is `draco`: its
// compressed attributes (POSITION, NORMAL, TEXCOORD_0/1, COLOR_0, TANGENT)
// and faces, decoded. Throws, naming `where`, for a mesh that cannot be decoded.
LocalTriangles decode_draco_primitive(const LoadContext& context, const tinygltf::Value& draco, const std::string& where);

}  // namespace xilight::scene::gltf
