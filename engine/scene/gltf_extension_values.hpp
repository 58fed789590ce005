// Internal to the glTF loader: reading a material extension's values the same
// way in each file that reads one (gltf_material.cpp,
// gltf_specular_glossiness.cpp). The types were checked before
// (gltf_schema.cpp); what is left is each value's range.
#pragma once

#include "scene/gltf_context.hpp"

#include <string>

namespace xilight::scene::gltf {

inline bool in_unit_range(double v) { return v >= 0.0 && v <= 1.0; }  // false for NaN

// extension[key] (element `element` of it for an array), a number in [0, 1],
// or `fallback` when the extension lacks it. Throws "WHERE: EXTENSION.KEY is
// outside [0, 1]".
inline float unit_factor(const LoadContext& context, const tinygltf::Value& extension, const char* extension_name,
                         const char* key, float fallback, const std::string& where, int element = -1) {
    if (!extension.Has(key)) return fallback;
    const tinygltf::Value& value = element < 0 ? extension.Get(key) : extension.Get(key).Get(element);
    const double number = value.GetNumberAsDouble();
    if (!in_unit_range(number)) context.fail(where + ": " + extension_name + "." + key + " is outside [0, 1]");
    return float(number);
}

// extension[key], a texture info object, as tinygltf's own type for
// texture_ref (an absent one has index -1).
inline tinygltf::TextureInfo texture_info(const tinygltf::Value& extension, const char* key) {
    tinygltf::TextureInfo info;
    if (!extension.Has(key)) return info;
    const tinygltf::Value& value = extension.Get(key);
    info.index = value.Get("index").GetNumberAsInt();
    if (value.Has("texCoord")) info.texCoord = value.Get("texCoord").GetNumberAsInt();
    if (value.Has("extensions") && value.Get("extensions").IsObject()) {
        const tinygltf::Value& extensions = value.Get("extensions");
        for (const std::string& name : extensions.Keys()) info.extensions[name] = extensions.Get(name);
    }
    return info;
}

}  // namespace xilight::scene::gltf
