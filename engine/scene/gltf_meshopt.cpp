#include "scene/gltf_meshopt.hpp"

#include "scene/gltf_context.hpp"

#include <meshoptimizer.h>

#include <string>

namespace xilight::scene::gltf {

namespace {

// Four zero bytes: tinygltf decodes no empty data URI.
constexpr const char* stand_in_uri = "data:application/octet-stream;base64,AAAAAA==";

// The meshopt codecs cannot expand data further than this (a vertex stream
// of constant bytes takes 2 bits per 16): a view that claims more is refused
// before anything is allocated.
constexpr std::size_t max_expansion = 256;

bool is_fallback(const tinygltf::Buffer& buffer) {
    const auto found = buffer.extensions.find(meshopt_extension);
    return found != buffer.extensions.end() && found->second.IsObject() && found->second.Has("fallback") &&
           found->second.Get("fallback").IsBool() && found->second.Get("fallback").Get<bool>();
}

// A non-negative integer member of the extension, or `fallback` when it is absent and one is given.
std::size_t unsigned_member(const std::filesystem::path& file, const tinygltf::Value& extension, const char* name,
                            const std::string& where, std::optional<std::size_t> fallback = std::nullopt) {
    if (!extension.Has(name)) {
        if (fallback) return *fallback;
        throw_scene_error(file, where + " lacks " + name);
    }
    const tinygltf::Value& value = extension.Get(name);
    if (!value.IsNumber() || value.GetNumberAsDouble() < 0.0 || value.GetNumberAsDouble() > 4294967295.0 ||
        value.GetNumberAsDouble() != double(std::size_t(value.GetNumberAsDouble()))) {
        throw_scene_error(file, where + "." + name + " is not an integer from 0 to 4294967295");
    }
    return std::size_t(value.GetNumberAsDouble());
}

std::string string_member(const std::filesystem::path& file, const tinygltf::Value& extension, const char* name,
                          const std::string& where, const char* fallback) {
    if (!extension.Has(name)) {
        if (fallback) return fallback;
        throw_scene_error(file, where + " lacks " + name);
    }
    if (!extension.Get(name).IsString()) throw_scene_error(file, where + "." + name + " is not a string");
    return extension.Get(name).Get<std::string>();
}

// The view's bytes, decompressed, checked against what the extension declares.
std::vector<unsigned char> decode_view(const std::filesystem::path& file, const tinygltf::Model& model,
                                       const tinygltf::Value& extension, const std::string& where) {
    if (!extension.IsObject()) throw_scene_error(file, where + " is not an object");
    const std::size_t buffer = unsigned_member(file, extension, "buffer", where);
    const std::size_t offset = unsigned_member(file, extension, "byteOffset", where, 0);
    const std::size_t length = unsigned_member(file, extension, "byteLength", where);
    const std::size_t stride = unsigned_member(file, extension, "byteStride", where);
    const std::size_t count = unsigned_member(file, extension, "count", where);
    const std::string mode = string_member(file, extension, "mode", where, nullptr);
    const std::string filter = string_member(file, extension, "filter", where, "NONE");

    if (buffer >= model.buffers.size()) {
        throw_scene_error(file, where + " refers to buffer " + std::to_string(buffer) + ", but the file has " +
                                    std::to_string(model.buffers.size()) + " buffers");
    }
    const std::vector<unsigned char>& source = model.buffers[buffer].data;
    if (offset > source.size() || length > source.size() - offset) {
        throw_scene_error(file, where + " (bytes " + std::to_string(offset) + " + " + std::to_string(length) +
                                    ") extends past the end of buffer " + std::to_string(buffer) + " (" +
                                    std::to_string(source.size()) + " bytes)");
    }
    const bool indices = mode == "TRIANGLES" || mode == "INDICES";
    if (mode != "ATTRIBUTES" && !indices) {
        throw_scene_error(file, where + " has mode '" + mode + "'; the extension defines ATTRIBUTES, TRIANGLES and INDICES");
    }
    if (indices ? (stride != 2 && stride != 4) : (stride == 0 || stride % 4 != 0 || stride > 256)) {
        throw_scene_error(file, where + " has byteStride " + std::to_string(stride) + "; " + mode +
                                    (indices ? " takes 2 or 4" : " takes a multiple of 4 up to 256"));
    }
    if (mode == "TRIANGLES" && count % 3 != 0) {
        throw_scene_error(file, where + " has count " + std::to_string(count) + ", not a multiple of 3 for TRIANGLES");
    }
    if (filter != "NONE" && mode != "ATTRIBUTES") {
        throw_scene_error(file, where + " has filter " + filter + ", which only ATTRIBUTES may have");
    }
    const bool filter_fits = filter == "NONE" || (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) ||
                             (filter == "QUATERNION" && stride == 8) || filter == "EXPONENTIAL";
    if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL") {
        throw_scene_error(file, where + " has filter '" + filter +
                                    "'; the extension defines NONE, OCTAHEDRAL, QUATERNION and EXPONENTIAL");
    }
    if (!filter_fits) {
        throw_scene_error(file, where + " has filter " + filter + " with byteStride " + std::to_string(stride) +
                                    " (OCTAHEDRAL takes 4 or 8, QUATERNION 8)");
    }
    if (count > (length * max_expansion + 4096) / stride) {
        throw_scene_error(file, where + " claims " + std::to_string(count) + " elements of " + std::to_string(stride) +
                                    " bytes from " + std::to_string(length) +
                                    " compressed bytes, more than the meshopt codecs can hold");
    }

    std::vector<unsigned char> decoded(count * stride);
    const unsigned char* compressed = source.data() + offset;
    const int result = mode == "ATTRIBUTES" ? meshopt_decodeVertexBuffer(decoded.data(), count, stride, compressed, length)
                       : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(decoded.data(), count, stride, compressed, length)
                                             : meshopt_decodeIndexSequence(decoded.data(), count, stride, compressed, length);
    if (result != 0) {
        throw_scene_error(file, where + ": the meshopt decoder refused its " + std::to_string(length) +
                                    " bytes (error " + std::to_string(result) +
                                    (result == -1 ? ": an encoding version it does not know" : ": malformed data") + ")");
    }
    if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(decoded.data(), count, stride);
    if (filter == "QUATERNION") meshopt_decodeFilterQuat(decoded.data(), count, stride);
    if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(decoded.data(), count, stride);
    return decoded;
}

}  // namespace

bool stand_in_for_meshopt_fallbacks(nlohmann::json& document) {
    const auto buffers = document.find("buffers");
    if (buffers == document.end() || !buffers->is_array()) return false;
    bool stood_in = false;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        nlohmann::json& buffer = (*buffers)[i];
        // A GLB's first buffer without a uri is its BIN chunk.
        if (!buffer.is_object() || buffer.contains("uri")) continue;
        const auto extensions = buffer.find("extensions");
        if (extensions == buffer.end() || !extensions->is_object() || !extensions->contains(meshopt_extension)) continue;
        const nlohmann::json& extension = (*extensions)[meshopt_extension];
        if (!extension.is_object() || extension.value("fallback", false) != true) continue;
        buffer["uri"] = stand_in_uri;
        buffer["byteLength"] = 4;
        stood_in = true;
    }
    return stood_in;
}

void decode_meshopt_buffer_views(const std::filesystem::path& file, tinygltf::Model& model) {
    std::vector<bool> stand_in(model.buffers.size());
    for (std::size_t b = 0; b < model.buffers.size(); ++b) {
        stand_in[b] = is_fallback(model.buffers[b]) && model.buffers[b].uri == stand_in_uri;
    }
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model.bufferViews[v];
        const std::string where = "buffer view " + std::to_string(v);
        const auto extension = view.extensions.find(meshopt_extension);
        if (extension == view.extensions.end()) {
            if (view.buffer >= 0 && std::size_t(view.buffer) < stand_in.size() && stand_in[std::size_t(view.buffer)]) {
                throw_scene_error(file, where + " reads buffer " + std::to_string(view.buffer) +
                                            ", an EXT_meshopt_compression fallback that holds no data, uncompressed");
            }
            continue;
        }
        std::vector<unsigned char> decoded = decode_view(file, model, extension->second, where + "'s " + meshopt_extension);
        if (view.byteLength > decoded.size()) {
            throw_scene_error(file, where + " has byteLength " + std::to_string(view.byteLength) + ", but its " +
                                        meshopt_extension + " decodes to " + std::to_string(decoded.size()) + " bytes");
        }
        tinygltf::Buffer own;
        own.name = where + " decoded";
        own.data = std::move(decoded);
        model.buffers.push_back(std::move(own));
        view.buffer = int(model.buffers.size() - 1);
        view.byteOffset = 0;
    }
    for (std::size_t b = 0; b < stand_in.size(); ++b) {
        if (stand_in[b]) model.buffers[b].data.clear();
    }
}

}  // namespace xilight::scene::gltf
