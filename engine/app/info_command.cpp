#include "app/info_command.hpp"

#include "app/exit_codes.hpp"
#include "app/render_command.hpp"
#include "app/report_text.hpp"

#include <glm/gtc/constants.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace xilight::app {
namespace {

std::string point(const scene::Scene& scene, glm::vec3 v) { return world_point(v, scene.origin); }

std::string list(const std::vector<std::string>& names) {
    if (names.empty()) return "none";
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

// "1 channel", "2 channels"; "1 mesh", "2 meshes".
std::string count(std::size_t n, const std::string& noun, const std::string& nouns = "") {
    return std::to_string(n) + " " + (n == 1 ? noun : nouns.empty() ? noun + "s" : nouns);
}

std::string quoted(const std::string& name) { return name.empty() ? "" : " '" + name + "'"; }

const char* alpha_mode_name(scene::AlphaMode mode) {
    switch (mode) {
    case scene::AlphaMode::opaque: return "opaque";
    case scene::AlphaMode::mask: return "mask";
    case scene::AlphaMode::blend: return "blend";
    }
    return "?";
}

void print_file(const scene::Scene& scene) {
    const scene::FileContents& c = scene.contents;
    std::printf("file: %s (glTF %s%s)\n", scene.source.string().c_str(), c.version.c_str(),
                c.generator.empty() ? "" : (", generator '" + c.generator + "'").c_str());
    std::printf("extensions used: %s\n", list(c.extensions_used).c_str());
    if (!c.extensions_required.empty()) std::printf("extensions required: %s\n", list(c.extensions_required).c_str());
    if (!c.extensions_unread.empty()) std::printf("extensions not read: %s\n", list(c.extensions_unread).c_str());
}

void print_geometry(const scene::Scene& scene) {
    std::size_t triangles = 0, vertices = 0;
    for (const scene::Primitive& p : scene.primitives) {
        triangles += p.indices.size() / 3;
        vertices += p.vertices.size();
    }
    const scene::FileContents& c = scene.contents;
    std::printf("geometry: %s, %s in %s (from %s on %s)\n", count(triangles, "triangle").c_str(),
                count(vertices, "vertex", "vertices").c_str(), count(scene.primitives.size(), "primitive").c_str(),
                count(c.meshes, "mesh", "meshes").c_str(), count(c.nodes, "node").c_str());
    std::printf("bounds: %s to %s (size %s)\n", point(scene, scene.bounds.min).c_str(),
                point(scene, scene.bounds.max).c_str(), triple(scene.bounds.extent()).c_str());
}

void print_camera(const scene::Scene& scene, const scene::Camera& camera, const std::string& label) {
    const std::string lens = camera.orthographic() ? format("orthographic, %g units tall", 2.0 * double(camera.ymag))
                                                   : format("fov %g", double(glm::degrees(camera.yfov)));
    std::printf("  %s: at %s looking along %s, up %s, %s\n", label.c_str(), point(scene, camera.position).c_str(),
                triple(camera.forward).c_str(), triple(camera.up).c_str(), lens.c_str());
}

void print_cameras(const scene::Scene& scene) {
    const auto& cameras = scene.cameras;
    std::printf("cameras: %zu%s\n", cameras.size(), cameras.empty() ? " (a default one frames the scene)" : "");
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        print_camera(scene, cameras[i], std::to_string(i) + quoted(cameras[i].name) + (i == 0 ? " (used unless --camera picks another)" : ""));
    }
    if (cameras.empty()) print_camera(scene, scene.camera, "default, square image");
}

void print_lights(const scene::Scene& scene) {
    const bool made = scene.lights.size() == 1 && scene.lights.front().is_default;
    std::printf("lights: %zu%s\n", made ? std::size_t(0) : scene.lights.size(),
                made ? " (a default sun and sky light the scene)" : "");
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const scene::Light& light = scene.lights[i];
        // An area light's name is its emitter's description ("mesh 7 'light' primitive 0").
        const std::string name = light.type == scene::LightType::area ? " (" + light.name + ")" : quoted(light.name);
        std::string line = format("  %zu%s: %s", i, name.c_str(), light_type_name(light.type));
        switch (light.type) {
        case scene::LightType::area:
            line += format(", %s around %s, radiance %s", count(light.triangles.size() / 3, "triangle").c_str(),
                           point(scene, light.position).c_str(), triple(light.color).c_str());
            break;
        case scene::LightType::directional:
            line += ", towards " + triple(light.direction) + ", irradiance " + triple(light.color);
            break;
        case scene::LightType::spot:
            line += format(" at %s towards %s, cone %g to %g degrees", point(scene, light.position).c_str(),
                           triple(light.direction).c_str(), double(glm::degrees(light.inner_cone)),
                           double(glm::degrees(light.outer_cone)));
            [[fallthrough]];
        case scene::LightType::point:
            if (light.type == scene::LightType::point) line += " at " + point(scene, light.position);
            line += ", intensity " + triple(light.color) + " W/sr";
            if (light.radius > 0.0f) line += format(", radius %g", double(light.radius));
            break;
        }
        std::printf("%s%s\n", line.c_str(), light.is_default ? " (default)" : "");
    }
}

void print_materials(const scene::Scene& scene) {
    std::printf("materials: %zu\n", scene.materials.size());
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const scene::Material& m = scene.materials[i];
        std::string line = format("  %zu%s: base colour %s", i, quoted(m.name).c_str(), triple(m.base_color).c_str());
        if (m.alpha != 1.0f) line += format(", alpha %g", double(m.alpha));
        line += format(", metallic %g, roughness %g", double(m.metallic), double(m.roughness));
        if (m.is_emissive()) line += ", emission " + triple(m.emission);
        if (m.has_sheen()) {
            line += ", sheen " + triple(m.sheen_color) + format(" of roughness %g", double(m.sheen_roughness));
        }
        if (m.clearcoat > 0.0f) line += format(", clear coat %g of roughness %g", double(m.clearcoat), double(m.clearcoat_roughness));
        if (m.unlit) line += ", unlit";
        if (m.ior != 1.5f) line += format(", ior %g", double(m.ior));
        if (m.specular != 1.0f || m.specular_color != glm::vec3(1.0f)) {
            line += format(", specular %g of colour ", double(m.specular)) + triple(m.specular_color);
        }
        if (m.alpha_mode != scene::AlphaMode::opaque) {
            line += std::string(", ") + alpha_mode_name(m.alpha_mode);
            if (m.alpha_mode == scene::AlphaMode::mask) line += format(" at %g", double(m.alpha_cutoff));
        }
        if (m.double_sided) line += ", double-sided";
        std::vector<std::string> textures;
        for (const scene::TextureSlot& slot : m.texture_slots()) {
            if (slot.ref->present()) textures.push_back(slot.name + (slot.ref->texcoord ? std::string(" (TEXCOORD_1)") : ""));
        }
        if (!textures.empty()) line += "; textures: " + list(textures);
        std::printf("%s\n", line.c_str());
    }
}

void print_animation(const scene::Scene& scene) {
    const scene::FileContents& c = scene.contents;
    std::printf("animations: %zu%s\n", c.animations.size(),
                c.animations.empty() ? "" : " (drawn at rest; render --time SECONDS poses them)");
    for (const scene::Animation& a : c.animations) {
        std::printf("  %s: %s, %g s\n", a.name.c_str(), count(a.channels, "channel").c_str(), a.seconds);
    }
    if (c.skins > 0) std::printf("skins: %zu\n", c.skins);
    if (c.morphed_primitives > 0) std::printf("morph targets: on %zu primitives\n", c.morphed_primitives);
}

}  // namespace

CLI::App* add_info_command(CLI::App& app, InfoOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "info", "List what a glTF file holds as xilight reads it: cameras, lights, materials, extensions, animations, "
                "triangles (no GPU needed)");
    cmd->add_option("scene", o.scene, "The .gltf or .glb file")->required();
    return cmd;
}

int run_info(const InfoOptions& o) {
    scene::Scene scene;
    if (const int code = load_scene(o.scene, scene); code != exit_ok) return code;
    print_file(scene);
    print_geometry(scene);
    print_cameras(scene);
    print_lights(scene);
    print_materials(scene);
    print_animation(scene);
    return exit_ok;
}

}  // namespace xilight::app
