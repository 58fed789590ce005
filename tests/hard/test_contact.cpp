// Contact shadows (issue 13): a unit box standing on the floor and a plate
// 0.05 thick lying flat on it (scenes/hard/contact_directional.gltf and
// contact_point.gltf). Where an occluder touches its receiver, a shadow-map
// bias lifts the shadow off the contact line and light leaks under the
// occluder (peter-panning). The floor right next to each contact line must be
// shadowed where the ray caster says so.
#include "hard_case.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::hard {
namespace {

constexpr std::size_t floor_primitive = 0, box_primitive = 1, plate_primitive = 2;  // make_hard_scenes.py

// The occluders' footprints on the floor, x and z (contact()).
struct Footprint {
    const char* name;
    std::size_t primitive;
    float x0, x1, z0, z1;
};
constexpr Footprint box{"box", box_primitive, -0.5f, 0.5f, -0.5f, 0.5f};
constexpr Footprint plate{"plate", plate_primitive, -1.0f, 1.0f, -3.0f, -1.5f};

// How far floor point p lies from the footprint's edge (its contact line),
// in texels across the light's view, as the edge band measures: the offset
// from the footprint's nearest point less its part along the light's ray.
float texels_from_contact(const Footprint& f, const scene::Light& light, const render::LightView& view, glm::vec3 p) {
    const glm::vec3 nearest(std::clamp(p.x, f.x0, f.x1), 0.0f, std::clamp(p.z, f.z0, f.z1));
    const glm::vec3 ray = glm::normalize(light.type == scene::LightType::directional ? light.direction
                                                                                      : p - light.position);
    const glm::vec3 offset = p - nearest;
    return glm::length(offset - glm::dot(offset, ray) * ray) / render::world_texel_size(view, p);
}

// The floor next to one occluder's contact lines, seen from close by: the
// judged pixels (beyond the edge band) must be right, and the report says
// how far from the contact line the first wrong pixel of any kind lies.
void check_contact(const std::string& file, const Footprint& occluder, glm::vec3 eye, glm::vec3 target) {
    scene::Scene scene = load_scene("scenes/hard/" + file + ".gltf");
    scene.camera = close_up_camera(eye, target);
    HardCase close(file + " " + occluder.name, std::move(scene));
    const render::LightView view = close.light_view();
    const auto& truth = close.truth();

    const ShadowErrors errors = close.shadow_errors(edge_band_texels, [&occluder](const PixelTruth& pixel) {
        return pixel.primitive == floor_primitive || pixel.primitive == occluder.primitive;
    });
    close.report("floor and " + std::string(occluder.name) + " at its contact line: " +
                 errors.describe(edge_band_texels) + " (limits 0 and 0)");

    // Floor pixels by distance from the contact line, in texels across the
    // light's view; those in shadow within a texel of it, all of them and
    // those beyond the edge band (judged).
    // A cascade's texels can be finer than the close-up's pixels: there "a
    // texel" is one of the whole scene's layer, whose size is world units.
    const auto within_1 = [&view](float from_contact, glm::vec3 p) {
        if (!view.cascaded()) return from_contact <= 1.0f;
        return from_contact * render::world_texel_size(view, p) <= view.texel_size;
    };
    std::size_t shadowed_within_1 = 0, rendered_within_1 = 0, judged_within_1 = 0, judged_rendered_within_1 = 0;
    float first_leak = INFINITY, first_acne = INFINITY, first_leak_edge = 0.0f, first_acne_edge = 0.0f;
    float texel = 0.0f;
    const scene::Light& light = close.scene().lights.front();
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelKind::receiver || truth[i].primitive != floor_primitive) continue;
        texel = std::max(texel, render::world_texel_size(view, truth[i].position));
        const float from_contact = texels_from_contact(occluder, light, view, truth[i].position);
        if (from_contact > 16.0f) continue;
        const bool in_shadow = rgb(close.hard(), i) != rgb(close.phong(), i);
        if (!truth[i].lit && within_1(from_contact, truth[i].position)) {
            ++shadowed_within_1;
            rendered_within_1 += in_shadow;
            if (truth[i].edge_texels > edge_band_texels) {
                ++judged_within_1;
                judged_rendered_within_1 += in_shadow;
            }
        }
        if (in_shadow == !truth[i].lit) continue;
        float& first = truth[i].lit ? first_acne : first_leak;
        if (from_contact < first) {
            first = from_contact;
            (truth[i].lit ? first_acne_edge : first_leak_edge) = truth[i].edge_texels;
        }
    }
    const auto first = [](float distance, float edge) {
        return std::isinf(distance) ? std::string("none within 16 texels")
                                    : number("%.2f", distance) + " texels (" + texels(edge) + " from a shadow edge)";
    };
    close.report("floor in shadow within 1 texel of the contact line: " + std::to_string(rendered_within_1) + " of " +
                 std::to_string(shadowed_within_1) + " rendered in shadow; of those more than " +
                 texels(edge_band_texels) + " texels from a shadow edge " + std::to_string(judged_rendered_within_1) +
                 " of " + std::to_string(judged_within_1) + " (1 texel = up to " + number("%.3g", texel) + " units" +
                 (view.cascaded() ? ", a cascade's; of the whole scene's layer " + number("%.3g", view.texel_size) : "") +
                 ")");
    close.report("first wrong floor pixel from the contact line: wrongly lit (peter-panning) " +
                 first(first_leak, first_leak_edge) + ", wrongly shadowed (acne) " +
                 first(first_acne, first_acne_edge));
    EXPECT_EQ(errors.acne, 0u);
    EXPECT_EQ(errors.leaks, 0u);
    EXPECT_GT(errors.lit, 300u) << "the close-up shows lit floor";
    // Wrongly lit pixels only at a shadow's edge, never along the contact line.
    if (!std::isinf(first_leak)) {
        EXPECT_LE(first_leak_edge, edge_band_texels);
    }
    if (!std::isinf(first_acne)) {
        EXPECT_LE(first_acne_edge, edge_band_texels);
    }
    if (occluder.primitive == box_primitive) {
        EXPECT_GT(judged_within_1, 50u) << "the close-up resolves the contact line";
        EXPECT_EQ(judged_rendered_within_1, judged_within_1) << "no light under the box";
    }
}

void check_wide(const std::string& file) {
    HardCase wide(file, load_scene("scenes/hard/" + file + ".gltf"));
    const render::LightView view = wide.light_view();
    wide.report(std::string(view.orthographic ? "orthographic" : "perspective") + " map, " +
                std::to_string(view.layers()) + " layer(s), " + std::to_string(view.map_size) + " texels across");
    const ShadowErrors errors = wide.shadow_errors();
    wide.report("every receiver: " + errors.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(errors.shadowed, 300u) << "the box's shadow";
    EXPECT_EQ(errors.acne, 0u);
    EXPECT_EQ(errors.leaks, 0u);
    wide.expect_common_properties();
}

// The light travels towards +x and a little +z: the box's shadow starts at its
// x = 0.5 and z = 0.5 faces, the plate's along x = 1 and z = -1.5.
void check_contacts(const std::string& file) {
    check_wide(file);
    check_contact(file, box, {1.5f, 0.9f, 0.9f}, {0.6f, 0.0f, 0.1f});
    check_contact(file, plate, {1.6f, 0.5f, -1.1f}, {0.9f, 0.0f, -1.9f});
}

using ContactShadows = HardCaseTest;

TEST_F(ContactShadows, DirectionalLight) { check_contacts("contact_directional"); }
TEST_F(ContactShadows, PointLight) { check_contacts("contact_point"); }

}  // namespace
}  // namespace xilight::hard
