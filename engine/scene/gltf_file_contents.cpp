#include "scene/gltf_file_contents.hpp"

#include "scene/gltf_extensions.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::scene::gltf {
namespace {

// The latest key time of an animation's samplers. glTF requires an input
// accessor's "max"; one without it (or out of range) counts as 0.
double animation_seconds(const tinygltf::Model& model, const tinygltf::Animation& animation) {
    double seconds = 0.0;
    for (const tinygltf::AnimationSampler& sampler : animation.samplers) {
        if (sampler.input < 0 || std::size_t(sampler.input) >= model.accessors.size()) continue;
        const std::vector<double>& max = model.accessors[std::size_t(sampler.input)].maxValues;
        if (!max.empty() && std::isfinite(max.front())) seconds = std::max(seconds, max.front());
    }
    return seconds;
}

}  // namespace

FileContents file_contents(const LoadContext& context) {
    const tinygltf::Model& model = context.model;
    FileContents contents;
    contents.version = model.asset.version;
    contents.generator = model.asset.generator;
    contents.extensions_used = model.extensionsUsed;
    contents.extensions_required = model.extensionsRequired;
    for (const std::string& name : model.extensionsUsed) {
        if (!read_in_full(name)) contents.extensions_unread.push_back(name);
    }
    contents.nodes = model.nodes.size();
    contents.meshes = model.meshes.size();
    contents.skins = model.skins.size();
    for (const tinygltf::Mesh& mesh : model.meshes) {
        contents.morphed_primitives += std::size_t(std::count_if(mesh.primitives.begin(), mesh.primitives.end(),
                                                                 [](const auto& p) { return !p.targets.empty(); }));
    }
    for (std::size_t i = 0; i < model.animations.size(); ++i) {
        const tinygltf::Animation& animation = model.animations[i];
        contents.animations.push_back({describe("animation", int(i), animation.name), animation.channels.size(),
                                       animation_seconds(model, animation)});
    }
    return contents;
}

}  // namespace xilight::scene::gltf
