// Internal to the glTF loader: the one list of glTF extensions it knows, and
// what a file loses where it uses one the renderer does not read.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace xilight::scene::gltf {

struct ExtensionSupport {
    std::string_view name;
    // Empty: read in full. Otherwise what a file that uses it loses, for the
    // warning ("the clear coat layer: ...").
    std::string_view lost;
};

// Every extension the loader knows, read or not; "" for one it does not know.
const ExtensionSupport* find_extension(std::string_view name);

// Whether the loader reads the extension in full (false for one it does not know).
bool read_in_full(std::string_view name);

// Throws SceneError for an extension in `document`'s extensionsRequired that
// is not read in full, before tinygltf parses what it cannot read (a Draco
// mesh's accessors have no buffer view).
void check_required_extensions(const std::filesystem::path& file, const nlohmann::json& document);

// One warning for each extension of `used` (extensionsUsed) not read in full,
// naming what is lost.
void warn_of_unread_extensions(const std::vector<std::string>& used, std::vector<std::string>& warnings);

}  // namespace xilight::scene::gltf
