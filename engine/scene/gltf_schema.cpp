// The types of the glTF properties the loader reads, checked on the JSON
// before tinygltf sees it. tinygltf skips an optional property of the wrong
// type without a word ("mesh": "0" leaves a node without its mesh), and casts
// an index of 2^32 to int, 0; a file like that must fail, not render wrongly.
// Properties the loader does not read, extras and unknown extensions are left
// alone, as glTF allows.
#include "scene/gltf_context.hpp"
#include "scene/gltf_extensions.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace xilight::scene::gltf {
namespace {

using nlohmann::json;

enum class Kind {
    index,     // an integer from 0 to 2^31 - 1 (tinygltf stores indices as int)
    size,      // an integer >= 0: counts, offsets, lengths
    integer,   // an enumerated value such as componentType or mode
    number,
    positive,  // a number > 0
    boolean,
    string,
    strings,   // an array of strings
    numbers,   // an array of `length` numbers (any length when 0)
    indices,   // an array of indices
    index_map, // an object whose values are indices (a primitive's attributes)
    object,    // an object with `fields`
    objects,   // an array of objects with `fields`
};

struct Field {
    const char* name;
    Kind kind;
    const std::vector<Field>* fields = nullptr;
    std::size_t length = 0;
};

const std::vector<Field> spot = {{"innerConeAngle", Kind::number}, {"outerConeAngle", Kind::number}};
const std::vector<Field> light = {{"type", Kind::string},      {"color", Kind::numbers, nullptr, 3},
                                  {"intensity", Kind::number}, {"range", Kind::positive},
                                  {"spot", Kind::object, &spot}, {"name", Kind::string}};
const std::vector<Field> lights_punctual = {{"lights", Kind::objects, &light}};
const std::vector<Field> root_extensions = {{"KHR_lights_punctual", Kind::object, &lights_punctual}};
const std::vector<Field> node_light = {{"light", Kind::index}};
const std::vector<Field> node_extensions = {{"KHR_lights_punctual", Kind::object, &node_light}};
const std::vector<Field> node = {{"name", Kind::string},
                                 {"mesh", Kind::index},
                                 {"camera", Kind::index},
                                 {"children", Kind::indices},
                                 {"matrix", Kind::numbers, nullptr, 16},
                                 {"translation", Kind::numbers, nullptr, 3},
                                 {"rotation", Kind::numbers, nullptr, 4},
                                 {"scale", Kind::numbers, nullptr, 3},
                                 {"extensions", Kind::object, &node_extensions}};
const std::vector<Field> primitive = {{"attributes", Kind::index_map},
                                      {"indices", Kind::index},
                                      {"material", Kind::index},
                                      {"mode", Kind::integer}};
const std::vector<Field> mesh = {{"name", Kind::string}, {"primitives", Kind::objects, &primitive}};
const std::vector<Field> accessor = {{"bufferView", Kind::index}, {"byteOffset", Kind::size},
                                     {"componentType", Kind::integer}, {"normalized", Kind::boolean},
                                     {"count", Kind::size},           {"type", Kind::string},
                                     {"min", Kind::numbers},          {"max", Kind::numbers}};
const std::vector<Field> buffer_view = {{"buffer", Kind::index},
                                        {"byteOffset", Kind::size},
                                        {"byteLength", Kind::size},
                                        {"byteStride", Kind::size},
                                        {"target", Kind::integer}};
const std::vector<Field> buffer = {{"uri", Kind::string}, {"byteLength", Kind::size}};
const std::vector<Field> image = {{"uri", Kind::string}, {"mimeType", Kind::string}, {"bufferView", Kind::index}};
// tinygltf reads a texture index of -1 as "no texture": the texture would vanish without a word.
const std::vector<Field> texture_info = {{"index", Kind::index}, {"texCoord", Kind::index}};
const std::vector<Field> normal_texture_info = {{"index", Kind::index}, {"texCoord", Kind::index}, {"scale", Kind::number}};
const std::vector<Field> pbr = {{"baseColorFactor", Kind::numbers, nullptr, 4},
                                {"metallicFactor", Kind::number},
                                {"roughnessFactor", Kind::number},
                                {"baseColorTexture", Kind::object, &texture_info},
                                {"metallicRoughnessTexture", Kind::object, &texture_info}};
const std::vector<Field> emissive_strength = {{"emissiveStrength", Kind::number}};
const std::vector<Field> specular_glossiness = {{"diffuseFactor", Kind::numbers, nullptr, 4},
                                                {"specularFactor", Kind::numbers, nullptr, 3},
                                                {"glossinessFactor", Kind::number},
                                                {"diffuseTexture", Kind::object, &texture_info},
                                                {"specularGlossinessTexture", Kind::object, &texture_info}};
const std::vector<Field> clearcoat = {{"clearcoatFactor", Kind::number},
                                      {"clearcoatRoughnessFactor", Kind::number},
                                      {"clearcoatTexture", Kind::object, &texture_info},
                                      {"clearcoatRoughnessTexture", Kind::object, &texture_info},
                                      {"clearcoatNormalTexture", Kind::object, &normal_texture_info}};
const std::vector<Field> ior = {{"ior", Kind::number}};
const std::vector<Field> specular = {{"specularFactor", Kind::number},
                                     {"specularColorFactor", Kind::numbers, nullptr, 3},
                                     {"specularTexture", Kind::object, &texture_info},
                                     {"specularColorTexture", Kind::object, &texture_info}};
const std::vector<Field> sheen = {{"sheenColorFactor", Kind::numbers, nullptr, 3},
                                  {"sheenRoughnessFactor", Kind::number},
                                  {"sheenColorTexture", Kind::object, &texture_info},
                                  {"sheenRoughnessTexture", Kind::object, &texture_info}};
const std::vector<Field> material_extensions = {{"KHR_materials_clearcoat", Kind::object, &clearcoat},
                                                {"KHR_materials_sheen", Kind::object, &sheen},
                                                {"KHR_materials_ior", Kind::object, &ior},
                                                {"KHR_materials_specular", Kind::object, &specular},
                                                {"KHR_materials_emissive_strength", Kind::object, &emissive_strength},
                                                {"KHR_materials_unlit", Kind::object},
                                                {"KHR_materials_pbrSpecularGlossiness", Kind::object, &specular_glossiness}};
const std::vector<Field> material = {{"name", Kind::string},
                                     {"pbrMetallicRoughness", Kind::object, &pbr},
                                     {"emissiveFactor", Kind::numbers, nullptr, 3},
                                     {"doubleSided", Kind::boolean},
                                     {"alphaMode", Kind::string},
                                     {"normalTexture", Kind::object, &texture_info},
                                     {"occlusionTexture", Kind::object, &texture_info},
                                     {"emissiveTexture", Kind::object, &texture_info},
                                     {"extensions", Kind::object, &material_extensions}};
const std::vector<Field> perspective = {{"yfov", Kind::positive}, {"znear", Kind::positive},
                                        {"zfar", Kind::positive}, {"aspectRatio", Kind::positive}};
const std::vector<Field> orthographic = {{"xmag", Kind::number}, {"ymag", Kind::number}, {"znear", Kind::number},
                                         {"zfar", Kind::positive}};
const std::vector<Field> camera = {{"type", Kind::string},
                                   {"perspective", Kind::object, &perspective},
                                   {"orthographic", Kind::object, &orthographic}};
const std::vector<Field> scene = {{"name", Kind::string}, {"nodes", Kind::indices}};
const std::vector<Field> asset = {{"version", Kind::string}, {"minVersion", Kind::string}};
const std::vector<Field> root = {{"asset", Kind::object, &asset},
                                 {"scene", Kind::index},
                                 {"scenes", Kind::objects, &scene},
                                 {"nodes", Kind::objects, &node},
                                 {"meshes", Kind::objects, &mesh},
                                 {"accessors", Kind::objects, &accessor},
                                 {"bufferViews", Kind::objects, &buffer_view},
                                 {"buffers", Kind::objects, &buffer},
                                 {"images", Kind::objects, &image},
                                 {"materials", Kind::objects, &material},
                                 {"cameras", Kind::objects, &camera},
                                 {"extensionsUsed", Kind::strings},
                                 {"extensionsRequired", Kind::strings},
                                 {"extensions", Kind::object, &root_extensions}};

// "a string", "an array", ...: how a message names what it found.
std::string found(const json& value) {
    switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return value.dump();
    default: return "not a value";
    }
}

class TypeChecker {
public:
    explicit TypeChecker(const std::filesystem::path& file) : file_(file) {}

    void check_fields(const json& object, const std::vector<Field>& fields, const std::string& path) const {
        for (const Field& field : fields) {
            const auto it = object.find(field.name);
            if (it != object.end()) check(*it, field, path.empty() ? field.name : path + "." + field.name);
        }
    }

private:
    [[noreturn]] void wrong(const std::string& path, const json& value, const std::string& expected) const {
        throw_scene_error(file_, path + " is " + found(value) + ", expected " + expected);
    }

    void check_index(const json& value, const std::string& path) const {
        if (!value.is_number_integer() || value.get<std::int64_t>() < 0 || value.get<std::int64_t>() > INT32_MAX) {
            wrong(path, value, "an index (an integer from 0 to 2147483647)");
        }
    }

    void check(const json& value, const Field& field, const std::string& path) const {
        switch (field.kind) {
        case Kind::index: check_index(value, path); return;
        case Kind::size:
            if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0)) {
                wrong(path, value, "an integer >= 0");
            }
            return;
        case Kind::integer:
            if (!value.is_number_integer()) wrong(path, value, "an integer");
            return;
        case Kind::number:
            if (!value.is_number()) wrong(path, value, "a number");
            return;
        case Kind::positive:
            if (!value.is_number() || !(value.get<double>() > 0.0)) wrong(path, value, "a number > 0");
            return;
        case Kind::boolean:
            if (!value.is_boolean()) wrong(path, value, "true or false");
            return;
        case Kind::string:
            if (!value.is_string()) wrong(path, value, "a string");
            return;
        case Kind::strings: check_array(value, path, "an array of strings", [&](const json& e, const std::string& p) {
                if (!e.is_string()) wrong(p, e, "a string");
            });
            return;
        case Kind::numbers: check_numbers(value, field.length, path); return;
        case Kind::indices:
            check_array(value, path, "an array of indices", [&](const json& e, const std::string& p) { check_index(e, p); });
            return;
        case Kind::index_map:
            if (!value.is_object()) wrong(path, value, "an object");
            for (const auto& [name, index] : value.items()) check_index(index, path + "." + name);
            return;
        case Kind::object:
            if (!value.is_object()) wrong(path, value, "an object");
            if (field.fields) check_fields(value, *field.fields, path);  // none: an object of no properties read
            return;
        case Kind::objects: check_array(value, path, "an array of objects", [&](const json& e, const std::string& p) {
                if (!e.is_object()) wrong(p, e, "an object");
                check_fields(e, *field.fields, p);
            });
            return;
        }
    }

    void check_numbers(const json& value, std::size_t length, const std::string& path) const {
        const std::string expected = length ? "an array of " + std::to_string(length) + " numbers" : "an array of numbers";
        if (!value.is_array()) wrong(path, value, expected);
        if (length && value.size() != length) {
            throw_scene_error(file_, path + " has " + std::to_string(value.size()) + " elements, expected " +
                                         std::to_string(length) + " numbers");
        }
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (!value[i].is_number()) wrong(path + "[" + std::to_string(i) + "]", value[i], "a number");
        }
    }

    template <typename CheckElement>
    void check_array(const json& value, const std::string& path, const std::string& expected,
                     const CheckElement& check_element) const {
        if (!value.is_array()) wrong(path, value, expected);
        for (std::size_t i = 0; i < value.size(); ++i) check_element(value[i], path + "[" + std::to_string(i) + "]");
    }

    const std::filesystem::path& file_;
};

// tinygltf hands an image stored in a buffer view to the image loader as a
// pointer into the buffer without checking that the view lies inside it: a
// view past the buffer's end would be read out of bounds. The types are
// checked by now (indices and sizes are non-negative integers).
void check_image_views(const std::filesystem::path& file, const json& document) {
    const auto images = document.find("images");
    if (images == document.end()) return;
    const json no_array = json::array();
    const json& views = document.contains("bufferViews") ? document["bufferViews"] : no_array;
    const json& buffers = document.contains("buffers") ? document["buffers"] : no_array;
    for (std::size_t i = 0; i < images->size(); ++i) {
        const json& image = (*images)[i];
        if (!image.contains("bufferView")) continue;
        const std::string name = "images[" + std::to_string(i) + "]";
        const auto v = image["bufferView"].get<std::uint64_t>();
        if (v >= views.size()) {
            throw_scene_error(file, name + " refers to buffer view " + std::to_string(v) + ", but the file has " +
                                        std::to_string(views.size()) + " buffer views");
        }
        const json& view = views[v];
        const auto b = view.value("buffer", std::uint64_t(0));
        if (!view.contains("buffer") || b >= buffers.size()) {
            throw_scene_error(file, "buffer view " + std::to_string(v) + " of " + name + " refers to buffer " +
                                        std::to_string(b) + ", but the file has " + std::to_string(buffers.size()) +
                                        " buffers");
        }
        const auto offset = view.value("byteOffset", std::uint64_t(0));
        const auto length = view.value("byteLength", std::uint64_t(0));
        const auto size = buffers[b].value("byteLength", std::uint64_t(0));
        if (offset > size || length > size - offset) {
            throw_scene_error(file, "buffer view " + std::to_string(v) + " of " + name + " (bytes " +
                                        std::to_string(offset) + " + " + std::to_string(length) +
                                        ") extends past the end of buffer " + std::to_string(b) + " (" +
                                        std::to_string(size) + " bytes)");
        }
    }
}

}  // namespace

void check_property_types(const std::filesystem::path& file, const json& document) {
    // Text that is not JSON, or not an object, is left to tinygltf's messages.
    if (!document.is_object()) return;
    TypeChecker(file).check_fields(document, root, "");
    check_required_extensions(file, document);
    check_image_views(file, document);
    // tinygltf keeps the matrix and drops the rest without a word.
    const auto nodes = document.find("nodes");
    for (std::size_t i = 0; nodes != document.end() && i < nodes->size(); ++i) {
        const json& node = (*nodes)[i];
        if (node.contains("matrix") && (node.contains("translation") || node.contains("rotation") || node.contains("scale"))) {
            throw_scene_error(file, "nodes[" + std::to_string(i) +
                                        "] has both a matrix and translation, rotation or scale (glTF allows one or "
                                        "the other)");
        }
    }
}

}  // namespace xilight::scene::gltf
