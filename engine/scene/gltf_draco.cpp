#include "scene/gltf_draco.hpp"

#include <draco/compression/decode.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>

namespace xilight::scene::gltf {

bool place_draco_accessors(nlohmann::json& document) {
    bool placed = false;
    if (!document.contains("meshes") || !document["meshes"].is_array() || !document.contains("accessors")) return false;
    nlohmann::json& accessors = document["accessors"];
    for (const auto& mesh : document["meshes"]) {
        if (!mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (const auto& primitive : mesh["primitives"]) {
            const auto extensions = primitive.find("extensions");
            if (extensions == primitive.end() || !extensions->contains(draco_extension)) continue;
            const nlohmann::json& draco = (*extensions)[draco_extension];
            if (!draco.is_object() || !draco.contains("bufferView") || !draco["bufferView"].is_number_integer()) continue;
            std::vector<nlohmann::json> references;
            if (primitive.contains("attributes")) {
                for (const auto& [name, index] : primitive["attributes"].items()) references.push_back(index);
            }
            if (primitive.contains("indices")) references.push_back(primitive["indices"]);
            for (const auto& index : references) {
                // The types were checked (gltf_schema.cpp): indices are non-negative integers.
                if (!index.is_number_unsigned() || index.get<std::size_t>() >= accessors.size()) continue;
                nlohmann::json& accessor = accessors[index.get<std::size_t>()];
                if (accessor.is_object() && !accessor.contains("bufferView")) {
                    accessor["bufferView"] = draco["bufferView"];
                    placed = true;
                }
            }
        }
    }
    return placed;
}

LocalTriangles decode_draco_primitive(const LoadContext& context, const tinygltf::Value& draco, const std::string& where) {
    const std::string name = where + ": " + draco_extension;
    if (!draco.IsObject() || !draco.Has("bufferView") || !draco.Get("bufferView").IsInt() || !draco.Has("attributes") ||
        !draco.Get("attributes").IsObject()) {
        context.fail(name + " must hold an integer bufferView and an object of attributes");
    }
    const auto& model = context.model;
    const int view_index = draco.Get("bufferView").GetNumberAsInt();
    if (view_index < 0 || std::size_t(view_index) >= model.bufferViews.size()) {
        context.fail(name + " refers to buffer view " + std::to_string(view_index) + ", but the file has " +
                     std::to_string(model.bufferViews.size()) + " buffer views");
    }
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(view_index)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) {
        context.fail(name + ": buffer view " + std::to_string(view_index) + " refers to a buffer the file lacks");
    }
    const std::vector<unsigned char>& data = model.buffers[std::size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
        context.fail(name + ": buffer view " + std::to_string(view_index) + " extends past the end of its buffer");
    }
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data.data() + view.byteOffset), view.byteLength);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) context.fail(name + ": the mesh cannot be decoded (" + decoded.status().error_msg_string() + ")");
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (mesh->num_points() > max_scene_vertices) {
        context.fail(name + ": the mesh decodes to " + std::to_string(mesh->num_points()) + " vertices, more than " +
                     std::to_string(max_scene_vertices));
    }

    const tinygltf::Value& attributes = draco.Get("attributes");
    // Each point's value, converted to float (normalized integers to [0, 1] or
    // [-1, 1]) and padded with (0, 0, 0, 1); empty when the mesh lacks it.
    auto attribute = [&](const char* attribute_name, int components) {
        std::vector<glm::vec4> values;
        if (!attributes.Has(attribute_name)) return values;
        const tinygltf::Value& id = attributes.Get(attribute_name);
        const draco::PointAttribute* source =
            id.IsInt() && id.GetNumberAsInt() >= 0 ? mesh->GetAttributeByUniqueId(std::uint32_t(id.GetNumberAsInt())) : nullptr;
        if (!source) {
            context.fail(name + ": " + attribute_name + " names no attribute of the mesh" +
                         (id.IsInt() ? " (" + std::to_string(id.GetNumberAsInt()) + ")" : ""));
        }
        const int stored = std::min<int>(source->num_components(), components);
        values.assign(mesh->num_points(), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        for (draco::PointIndex::ValueType p = 0; p < mesh->num_points(); ++p) {
            float out[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            if (!source->ConvertValue<float>(source->mapped_index(draco::PointIndex(p)), std::int8_t(stored), out)) {
                context.fail(name + ": " + attribute_name + " cannot be read as numbers");
            }
            values[p] = glm::vec4(out[0], out[1], out[2], out[3]);
        }
        return values;
    };
    auto vec3s = [](const std::vector<glm::vec4>& v) { return std::vector<glm::vec3>(v.begin(), v.end()); };
    auto vec2s = [](const std::vector<glm::vec4>& v) { return std::vector<glm::vec2>(v.begin(), v.end()); };

    LocalTriangles local;
    local.positions = vec3s(attribute("POSITION", 3));
    if (local.positions.empty()) context.fail(name + " has no POSITION attribute");
    local.normals = vec3s(attribute("NORMAL", 3));
    local.uv0 = vec2s(attribute("TEXCOORD_0", 2));
    local.uv1 = vec2s(attribute("TEXCOORD_1", 2));
    local.colors = attribute("COLOR_0", 4);
    for (glm::vec4& c : local.colors) c = glm::clamp(c, 0.0f, 1.0f);
    local.tangents = attribute("TANGENT", 4);
    local.indices.reserve(3 * std::size_t(mesh->num_faces()));
    for (draco::FaceIndex::ValueType f = 0; f < mesh->num_faces(); ++f) {
        for (const draco::PointIndex& corner : mesh->face(draco::FaceIndex(f))) local.indices.push_back(corner.value());
    }
    return local;
}

}  // namespace xilight::scene::gltf
