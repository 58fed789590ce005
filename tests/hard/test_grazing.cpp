// A floor lit at grazing incidence, where shadow maps show acne: a texel's
// footprint on the floor spans a long range of depths. The normal offset and
// the slope-scaled bias must keep the floor clear, and must not open a gap
// (peter-panning) between the box standing on it and the box's shadow.
#include "hard_case.hpp"

namespace xilight::hard {
namespace {

constexpr std::size_t floor_primitive = 0;  // scripts/make_hard_scenes.py writes the floor first
constexpr float acne_limit = 0.001f;        // fraction of the lit floor away from shadow edges

// The floor behind an occluder's base, seen from close by: wrongly lit pixels
// there are a peter-panning gap.
void check_contact(const std::string& file, const std::string& occluder, glm::vec3 eye, glm::vec3 target) {
    scene::Scene scene = load_scene("scenes/hard/" + file + ".gltf");
    scene.camera = close_up_camera(eye, target);  // the floor just behind the box's shadow-side base
    HardCase close(file + " " + occluder, std::move(scene));
    const ShadowErrors contact = close.shadow_errors(edge_band_texels, on_primitive(floor_primitive));
    close.report("floor at the " + occluder + "'s base: " + contact.describe(edge_band_texels));
    close.report("contact gap: every wrongly lit floor pixel lies within " + texels(contact.worst_leak_texels) +
                 " texels of the true shadow's edge (limit " + texels(edge_band_texels) + ", 1 texel = " +
                 number("%.3g", close.light_view().texel_size) + " units across the light)");
    EXPECT_GT(contact.shadowed, 300u) << "the close-up shows the contact shadow";
    EXPECT_EQ(contact.leaks, 0u);
    EXPECT_LE(contact.worst_leak_texels, edge_band_texels);
    EXPECT_LE(contact.worst_acne_texels, edge_band_texels);
}

void check_grazing_floor(const std::string& file, glm::vec3 close_up_eye, glm::vec3 close_up_target) {
    HardCase wide(file, load_scene("scenes/hard/" + file + ".gltf"));
    const ShadowErrors floor = wide.shadow_errors(edge_band_texels, on_primitive(floor_primitive));
    wide.report("floor: " + floor.describe(edge_band_texels));
    wide.report("acne on the lit floor: " + number("%.3f", 100.0 * double(floor.acne) / double(floor.lit)) +
                "% (limit " + number("%.1f", 100.0 * acne_limit) + "%)");
    EXPECT_GT(floor.lit, 1000u) << "most of the floor is lit";
    EXPECT_GT(floor.shadowed, 100u) << "the box casts a shadow";
    EXPECT_LE(double(floor.acne), acne_limit * double(floor.lit));
    EXPECT_EQ(floor.leaks, 0u);
    wide.expect_common_properties();
    check_contact(file, "box", close_up_eye, close_up_target);
}

using Grazing = HardCaseTest;

// The light travels along +X: the box's shadow starts at its x = 0.5 face
// (a closed occluder: the midpoint needs no bias), the fence's at x = 0 (one
// layer: the slope-scaled bias applies, capped at 9 texels).
void check_directional(const std::string& file) {
    check_grazing_floor(file, {2.2f, 1.6f, 1.4f}, {0.9f, 0.0f, 0.0f});
    check_contact(file, "fence", {3.0f, 2.5f, 4.5f}, {2.0f, 0.0f, 2.0f});
}

TEST_F(Grazing, Directional80Degrees) { check_directional("grazing_80"); }
TEST_F(Grazing, Directional85Degrees) { check_directional("grazing_85"); }
TEST_F(Grazing, Directional89Degrees) { check_directional("grazing_89"); }

// A point light 0.55 above the floor: a perspective map, incidence 80 to 89
// degrees over most of the floor, 85 degrees at the 0.3-unit box.
TEST_F(Grazing, PointLight) { check_grazing_floor("grazing_point", {1.1f, 0.7f, 0.7f}, {0.5f, 0.0f, 0.0f}); }

}  // namespace
}  // namespace xilight::hard
