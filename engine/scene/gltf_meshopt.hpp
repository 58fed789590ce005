// Internal to the glTF loader: EXT_meshopt_compression, with Debian's
// libmeshoptimizer. A compressed buffer view's bytes lie in a "fallback"
// buffer that often holds no data at all (no uri), which tinygltf refuses; so
// before tinygltf reads the document each such buffer is given a 4-byte
// stand-in, and after it each compressed view is decoded into a buffer of
// its own.
#pragma once

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <filesystem>

namespace xilight::scene::gltf {

inline constexpr const char* meshopt_extension = "EXT_meshopt_compression";

// Gives each fallback buffer without a uri the stand-in; false when the
// document has none.
bool stand_in_for_meshopt_fallbacks(nlohmann::json& document);

// Decodes every buffer view compressed with the extension (attributes, with
// their octahedral, quaternion or exponential filter; triangles; index
// sequences) and points it at its decoded bytes. A fallback buffer is
// emptied: a view that reads it uncompressed is an error. Throws SceneError
// naming `file`, the view and the problem for a malformed extension or data
// the decoder refuses.
void decode_meshopt_buffer_views(const std::filesystem::path& file, tinygltf::Model& model);

}  // namespace xilight::scene::gltf
