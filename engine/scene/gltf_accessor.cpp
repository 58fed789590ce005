#include "scene/gltf_accessor.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <type_traits>
#include <string>

namespace xilight::scene::gltf {

// Elements are copied as they lie in the buffer; glTF stores them little-endian.
static_assert(std::endian::native == std::endian::little);

namespace {

std::string type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "type " + std::to_string(type);
    }
}

std::string component_type_name(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte (5120)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte (5121)";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "short (5122)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short (5123)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int (5125)";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float (5126)";
        default: return "component type " + std::to_string(component_type);
    }
}

// Where an accessor's elements lie in memory, once every bound is checked.
struct ElementRange {
    const unsigned char* first = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
};

// Whether integer components must, may or must not be normalized.
enum class Normalized { must, may, must_not };

ElementRange locate(const LoadContext& context, int index, std::string_view role,
                    std::initializer_list<int> component_types, int type, Normalized normalized) {
    const auto& model = context.model;
    if (index < 0 || std::size_t(index) >= model.accessors.size()) {
        context.fail(std::string(role) + " refers to accessor " + std::to_string(index) + ", but the file has " +
                     std::to_string(model.accessors.size()) + " accessors");
    }
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(index)];
    const std::string name = describe("accessor", index, accessor.name) + " (" + std::string(role) + ")";

    if (accessor.sparse.isSparse) context.fail(name + " is sparse; sparse accessors are not supported");
    if (accessor.type != type) {
        context.fail(name + " has type " + type_name(accessor.type) + ", expected " + type_name(type));
    }
    if (std::find(component_types.begin(), component_types.end(), accessor.componentType) == component_types.end()) {
        std::string expected;
        for (int allowed : component_types) expected += (expected.empty() ? "" : " or ") + component_type_name(allowed);
        const bool quantizable = role.rfind("POSITION", 0) == 0 || role.rfind("NORMAL", 0) == 0 ||
                                 role.rfind("TANGENT", 0) == 0 || role.rfind("TEXCOORD", 0) == 0;
        context.fail(name + " has component type " + component_type_name(accessor.componentType) + ", expected " +
                     expected + (quantizable && !context.quantized() ? " (others need KHR_mesh_quantization)" : ""));
    }
    // The spec forbids normalized floats and normalized indices, and wants
    // integer texture coordinates and colours normalized unless quantized.
    const bool is_float = accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (accessor.normalized && (is_float || normalized == Normalized::must_not)) {
        context.fail(name + " is normalized, which " + std::string(role) + " must not be");
    }
    if (!accessor.normalized && !is_float && normalized == Normalized::must) {
        context.fail(name + " has integer components that are not normalized" +
                     std::string(context.quantized() ? "" : " (that needs KHR_mesh_quantization)"));
    }
    if (accessor.count == 0) context.fail(name + " has count 0");
    if (accessor.bufferView < 0) context.fail(name + " has no buffer view; accessors without data are not supported");
    if (std::size_t(accessor.bufferView) >= model.bufferViews.size()) {
        context.fail(name + " refers to buffer view " + std::to_string(accessor.bufferView) + ", but the file has " +
                     std::to_string(model.bufferViews.size()) + " buffer views");
    }

    const tinygltf::BufferView& view = model.bufferViews[std::size_t(accessor.bufferView)];
    const std::string view_name = "buffer view " + std::to_string(accessor.bufferView);
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) {
        context.fail(view_name + " refers to buffer " + std::to_string(view.buffer) + ", but the file has " +
                     std::to_string(model.buffers.size()) + " buffers");
    }
    const std::size_t buffer_size = model.buffers[std::size_t(view.buffer)].data.size();
    if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
        context.fail(view_name + " (bytes " + std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                     ") extends past the end of buffer " + std::to_string(view.buffer) + " (" +
                     std::to_string(buffer_size) + " bytes)");
    }

    const auto component_size = std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(accessor.componentType)));
    const auto element_size = component_size * std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(type)));
    std::size_t stride = element_size;
    if (view.byteStride != 0) {
        if (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0) {
            context.fail(view_name + " has byteStride " + std::to_string(view.byteStride) +
                         "; it must be a multiple of 4 from 4 to 252");
        }
        if (view.byteStride < element_size) {
            context.fail(view_name + " has byteStride " + std::to_string(view.byteStride) + ", less than the " +
                         std::to_string(element_size) + "-byte elements of " + name);
        }
        stride = view.byteStride;
    }
    if (accessor.byteOffset % component_size != 0 || (view.byteOffset + accessor.byteOffset) % component_size != 0) {
        context.fail(name + " starts at byte " + std::to_string(accessor.byteOffset) + " of " + view_name +
                     " (byte " + std::to_string(view.byteOffset) + " of its buffer), not a multiple of its " +
                     std::to_string(component_size) + "-byte components");
    }
    // Written to avoid overflow: a huge count must fail here, before anything is allocated.
    const bool fits = accessor.byteOffset <= view.byteLength && element_size <= view.byteLength - accessor.byteOffset &&
                      accessor.count - 1 <= (view.byteLength - accessor.byteOffset - element_size) / stride;
    if (!fits) {
        context.fail(name + " reads past the end of " + view_name + ": " + std::to_string(accessor.count) + " elements of " +
                     std::to_string(element_size) + " bytes, stride " + std::to_string(stride) + ", from byte " +
                     std::to_string(accessor.byteOffset) + " do not fit in its " + std::to_string(view.byteLength) +
                     " bytes");
    }

    const unsigned char* buffer = model.buffers[std::size_t(view.buffer)].data.data();
    return {buffer + view.byteOffset + accessor.byteOffset, stride, accessor.count, accessor.componentType};
}

// Component `c` of an element of integers as glTF defines it: a normalized
// one maps to [0, 1] (unsigned) or [-1, 1] (signed, the most negative value clamped).
template <typename Int>
float integer_component(const unsigned char* element, std::size_t c, bool normalized) {
    Int v;
    std::memcpy(&v, element + sizeof v * c, sizeof v);
    const float value = float(v);
    if (!normalized) return value;
    const float largest = float(std::numeric_limits<Int>::max());
    return std::is_signed_v<Int> ? std::max(value / largest, -1.0f) : value / largest;
}

float component(const unsigned char* element, int component_type, std::size_t c, bool normalized) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return integer_component<std::int8_t>(element, c, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return integer_component<std::uint8_t>(element, c, normalized);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return integer_component<std::int16_t>(element, c, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return integer_component<std::uint16_t>(element, c, normalized);
        default: {
            float value;
            std::memcpy(&value, element + sizeof value * c, sizeof value);
            return value;
        }
    }
}

}  // namespace

namespace {

// The elements of an accessor of `type` whose component types `components` allows.
ElementRange locate_components(const LoadContext& context, int accessor, std::string_view role, int type,
                               Components components) {
    constexpr int f = TINYGLTF_COMPONENT_TYPE_FLOAT, b = TINYGLTF_COMPONENT_TYPE_BYTE,
                  ub = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, s16 = TINYGLTF_COMPONENT_TYPE_SHORT,
                  us = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    switch (components) {
        case Components::floats: return locate(context, accessor, role, {f}, type, Normalized::must_not);
        case Components::floats_or_normalized_unsigned:
            return locate(context, accessor, role, {f, ub, us}, type, Normalized::must);
        case Components::floats_or_normalized: return locate(context, accessor, role, {f, b, ub, s16, us}, type, Normalized::must);
        case Components::quantized_position:
            return locate(context, accessor, role, {f, b, ub, s16, us}, type, Normalized::may);
        case Components::quantized_direction: return locate(context, accessor, role, {f, b, s16}, type, Normalized::must);
        case Components::unsigned_integers: return locate(context, accessor, role, {ub, us}, type, Normalized::must_not);
    }
    return {};
}

}  // namespace

std::vector<glm::vec4> read_vertex_attribute(const LoadContext& context, int accessor, std::string_view role,
                                            std::initializer_list<int> types, Components components) {
    const auto& accessors = context.model.accessors;
    // The type decides the layout; locate() reports a bad index or any other type.
    const int stored = accessor >= 0 && std::size_t(accessor) < accessors.size() ? accessors[std::size_t(accessor)].type : 0;
    const int type = std::find(types.begin(), types.end(), stored) != types.end() ? stored : *types.begin();
    const ElementRange range = locate_components(context, accessor, role, type, components);
    const bool normalized = accessors[std::size_t(accessor)].normalized;
    const auto count = std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(type)));
    std::vector<glm::vec4> values(range.count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < range.count; ++i) {
        const unsigned char* element = range.first + i * range.stride;
        for (std::size_t c = 0; c < count; ++c) values[i][int(c)] = component(element, range.component_type, c, normalized);
    }
    return values;
}

std::vector<float> read_floats(const LoadContext& context, int accessor, std::string_view role, int type,
                               Components components) {
    const ElementRange range = locate_components(context, accessor, role, type, components);
    const bool normalized = context.model.accessors[std::size_t(accessor)].normalized;
    const auto count = std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(type)));
    std::vector<float> values(range.count * count);
    for (std::size_t i = 0; i < range.count; ++i) {
        const unsigned char* element = range.first + i * range.stride;
        for (std::size_t c = 0; c < count; ++c) values[i * count + c] = component(element, range.component_type, c, normalized);
    }
    return values;
}

std::vector<glm::vec3> read_vec3(const LoadContext& context, int accessor, std::string_view role, Components components) {
    const std::vector<glm::vec4> values = read_vertex_attribute(context, accessor, role, {TINYGLTF_TYPE_VEC3}, components);
    std::vector<glm::vec3> vec3s(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) vec3s[i] = glm::vec3(values[i]);
    return vec3s;
}

std::vector<std::uint32_t> read_indices(const LoadContext& context, int accessor, std::string_view role,
                                        std::size_t vertex_count) {
    const ElementRange range =
        locate(context, accessor, role,
               {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
               TINYGLTF_TYPE_SCALAR, Normalized::must_not);
    std::vector<std::uint32_t> indices(range.count);
    for (std::size_t i = 0; i < range.count; ++i) {
        const unsigned char* element = range.first + i * range.stride;
        std::uint32_t value = 0;
        if (range.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            value = *element;
        } else if (range.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t v16;
            std::memcpy(&v16, element, sizeof v16);
            value = v16;
        } else {
            std::memcpy(&value, element, sizeof value);
        }
        if (value >= vertex_count) {
            context.fail("index " + std::to_string(value) + " at element " + std::to_string(i) + " of " +
                         describe("accessor", accessor, context.model.accessors[std::size_t(accessor)].name) + " (" +
                         std::string(role) + ") is out of range: the primitive has " + std::to_string(vertex_count) +
                         " vertices");
        }
        indices[i] = value;
    }
    return indices;
}

}  // namespace xilight::scene::gltf
