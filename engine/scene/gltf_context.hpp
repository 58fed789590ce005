// Internal to the glTF loader: the parsed document, the file it came from and
// the warnings collected while converting it.
#pragma once

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace xilight::scene::gltf {

// Throws SceneError("<file>: <problem>"), the one format of every loader error.
[[noreturn]] void throw_scene_error(const std::filesystem::path& file, std::string_view problem);

// The bytes of a scene file; throws unless it is a readable regular file.
std::vector<unsigned char> read_file(const std::filesystem::path& file);

// Parses the contents of a .gltf or .glb file (told apart by the GLB magic,
// not by the extension; at most 4 GiB, as tinygltf takes the length as
// unsigned int). Images are kept as their encoded bytes (gltf_textures.hpp decodes them).
// External URIs are looked up beside `file`, and only regular files are read.
// Any tinygltf error, and any required extension the loader does not read,
// throws; tinygltf warnings are appended to `warnings`.
tinygltf::Model parse_document(std::span<const unsigned char> bytes, const std::filesystem::path& file,
                               std::vector<std::string>& warnings);

// Throws when a property the loader reads has the wrong JSON type or an index
// is out of int's range ("nodes[3].mesh is a string, expected an index"):
// tinygltf would skip or wrap it silently. Called by parse_document.
void check_property_types(const std::filesystem::path& file, const nlohmann::json& document);

// Where, in a document's JSON, the headers of its "uri" members' data URIs
// have upper-case letters ("DATA:Application/Octet-Stream;BASE64,"). Media
// types and the scheme are case-insensitive, but tinygltf knows the
// lower-case spellings only; parse_document lowers these letters, which keeps
// every length and offset. Usually empty.
std::vector<std::size_t> data_uri_upper_case_letters(std::span<const unsigned char> json);

struct LoadContext {
    std::filesystem::path file;
    tinygltf::Model model;
    std::vector<std::string>& warnings;

    [[noreturn]] void fail(std::string_view problem) const { throw_scene_error(file, problem); }
    void warn(std::string problem) const { warnings.push_back(std::move(problem)); }
    // KHR_mesh_quantization: vertex attributes may have integer components.
    bool quantized() const {
        const auto& used = model.extensionsUsed;
        return std::find(used.begin(), used.end(), "KHR_mesh_quantization") != used.end();
    }
};

// "mesh 2 'floor'" or "mesh 2" when unnamed: how messages name glTF objects.
std::string describe(std::string_view kind, int index, const std::string& name);

}  // namespace xilight::scene::gltf
