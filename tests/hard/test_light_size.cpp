// Area lights at the ends of the size range (issue 13): one so small that it
// is nearly a point (scenes/hard/penumbra_tiny.gltf, 0.01 across, whose
// penumbra is narrower than a shadow-map texel) and one much larger than the
// scene it lights (scenes/hard/area_light_huge.gltf, a ceiling 20 units
// across, 3 units over a floor with a unit box).
#include "hard_case.hpp"

#include "lighting/area_light.hpp"
#include "lighting/light_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace xilight::hard {
namespace {

constexpr std::size_t floor_primitive = 0;  // mesh order in scripts/make_hard_scenes.py
constexpr float white_albedo = 0.8f;        // the generator's WHITE

using LightSize = HardCaseTest;

// The soft technique's maps, as the renderer fits them (render/renderer.cpp):
// from the light's sample points, each shadow_map / ceil(sqrt(K)) across.
render::LightView soft_light_view(const scene::Scene& scene, std::uint32_t shadow_map, std::uint32_t samples = 16) {
    const scene::Light& light = scene.lights.front();
    const std::vector<glm::vec3> eyes = lighting::area_light_samples(light.triangles, samples);
    const auto side = static_cast<std::uint32_t>(std::ceil(std::sqrt(double(samples))));
    return render::fit_light_view(scene, light, std::max(shadow_map / side, 16u), eyes);
}

// ---------------------------------------------------------------------------
// A light 0.01 across: soft must cast hard's shadow.

constexpr float tiny_side = 0.01f, tiny_height = 4.0f, tiny_plate_height = 2.0f;  // penumbra(0.01)

// The square light nearly a point: its exact penumbra on the floor is
// side (H - h) / h = 0.01 units wide, under a texel of either technique's
// maps. Away from the shadow edge (x = 0 on the floor) soft must equal hard,
// pixel for pixel: lit where the ray caster says lit, black in shadow.
TEST_F(LightSize, TinyAreaLightCastsTheHardShadow) {
    HardCase tiny("penumbra_tiny", load_scene("scenes/hard/penumbra_tiny.gltf"), 2048);
    const render::LightView hard_view = tiny.light_view();
    const render::LightView soft_view = soft_light_view(tiny.scene(), 2048);
    ASSERT_FALSE(hard_view.cube());
    ASSERT_FALSE(soft_view.cube());
    // Both look straight down from the emitter's plane: the floor lies at depth 4.
    const float hard_texel = hard_view.texel_size * tiny_height, soft_texel = soft_view.texel_size * tiny_height;
    const float penumbra_width = tiny_side * (tiny_height - tiny_plate_height) / tiny_plate_height;
    tiny.report("exact penumbra " + number("%.3g", penumbra_width) + " units wide: " +
                number("%.2f", penumbra_width / hard_texel) + " of hard's texels (" + number("%.3g", hard_texel) +
                " units on the floor), " + number("%.2f", penumbra_width / soft_texel) + " of soft's (" +
                number("%.3g", soft_texel) + ")");
    EXPECT_LT(penumbra_width, hard_texel) << "the penumbra is narrower than a texel";

    const ShadowErrors hard = tiny.shadow_errors(edge_band_texels, on_primitive(floor_primitive));
    tiny.report("hard, floor: " + hard.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_EQ(hard.acne, 0u);
    EXPECT_EQ(hard.leaks, 0u);
    EXPECT_GT(hard.shadowed, 2000u);
    EXPECT_GT(hard.lit, 2000u);

    // soft against hard and against the truth, by distance from the edge
    // line in soft's texels.
    constexpr float band = 2.0f;  // soft texels
    constexpr float tolerance = 1e-5f;  // of phong
    std::size_t judged_lit = 0, judged_shadowed = 0, acne = 0, leaks = 0, differ_from_hard = 0, penumbra_pixels = 0;
    float farthest_difference = 0.0f, penumbra_lo = 1e30f, penumbra_hi = -1e30f;
    const auto& truth = tiny.truth();
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelKind::receiver || truth[i].primitive != floor_primitive) continue;
        const float phong = rgb(tiny.phong(), i).r, soft = rgb(tiny.soft(), i).r, hard_value = rgb(tiny.hard(), i).r;
        const float from_edge = std::abs(truth[i].position.x) / soft_texel;
        const float share = soft / phong;
        if (share > 0.02f && share < 0.98f) {
            ++penumbra_pixels;
            penumbra_lo = std::min(penumbra_lo, truth[i].position.x);
            penumbra_hi = std::max(penumbra_hi, truth[i].position.x);
        }
        if (std::abs(soft - hard_value) > tolerance * phong) {
            ++differ_from_hard;
            farthest_difference = std::max(farthest_difference, from_edge);
        }
        if (from_edge <= band) continue;
        if (truth[i].lit) {
            ++judged_lit;
            acne += soft < (1.0f - tolerance) * phong;
        } else {
            ++judged_shadowed;
            leaks += soft > tolerance * phong;
        }
    }
    tiny.report("soft, floor more than " + number("%.0f", band) + " of soft's texels from the edge: " +
                std::to_string(judged_lit) + " lit, " + std::to_string(judged_shadowed) + " shadowed; acne " +
                std::to_string(acne) + ", leaks " + std::to_string(leaks) + " (limits 0 and 0)");
    tiny.report("soft differs from hard (by more than 1e-5 of phong) at " + std::to_string(differ_from_hard) +
                " floor pixels, all within " + number("%.2f", farthest_difference) + " of soft's texels (" +
                number("%.2f", farthest_difference * soft_texel / hard_texel) + " of hard's) of the edge (limit " +
                number("%.0f", band) + ")");
    if (penumbra_pixels) {
        tiny.report("soft's penumbra (share 0.02 to 0.98): " + std::to_string(penumbra_pixels) + " pixels, x from " +
                    number("%.4f", penumbra_lo) + " to " + number("%.4f", penumbra_hi) + " (" +
                    number("%.2f", (penumbra_hi - penumbra_lo) / soft_texel) + " of soft's texels)");
    } else {
        tiny.report("soft's penumbra (share 0.02 to 0.98): no pixel");
    }
    EXPECT_GT(judged_lit, 2000u);
    EXPECT_GT(judged_shadowed, 2000u);
    EXPECT_EQ(acne, 0u);
    EXPECT_EQ(leaks, 0u);
    EXPECT_LE(farthest_difference, band);
    EXPECT_EQ(bad_values(tiny.soft()), 0u);
    tiny.expect_common_properties();
}

// ---------------------------------------------------------------------------
// A light 20 across over a floor with a unit box.

constexpr double huge_height = 3.0, huge_half = 10.0, huge_radiance = 1.0;  // area_light_huge()
constexpr glm::dvec3 box_lo(-0.5, 0.0, -0.5), box_hi(0.5, 1.0, 0.5);

// The cosine-weighted solid angle of a rectangle parallel to the receiver, h
// above it, spanning [0, a] x [0, b] from the point below one of its corners
// (pi times the classic form factor from a differential area to a parallel
// rectangle), extended as an odd function of a and b so that rectangles add up.
double corner_rectangle(double a, double b, double h) {
    const double x = std::abs(a) / h, y = std::abs(b) / h;
    const double sx = std::sqrt(1.0 + x * x), sy = std::sqrt(1.0 + y * y);
    const double f = 0.5 * (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy));
    return (a < 0.0) != (b < 0.0) ? -f : f;
}

// Irradiance at floor point p from the whole emitter, in closed form.
double exact_unoccluded_irradiance(glm::dvec3 p) {
    const double h = huge_height - p.y;
    const double x0 = -huge_half - p.x, x1 = huge_half - p.x, z0 = -huge_half - p.z, z1 = huge_half - p.z;
    return huge_radiance * (corner_rectangle(x1, z1, h) - corner_rectangle(x0, z1, h) - corner_rectangle(x1, z0, h) +
                            corner_rectangle(x0, z0, h));
}

// The part of a polygon on the positive side of plane (n, d): dot(n, x) + d >= 0.
std::vector<glm::dvec3> clip(const std::vector<glm::dvec3>& polygon, glm::dvec3 n, double d) {
    std::vector<glm::dvec3> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const double da = glm::dot(n, a) + d, db = glm::dot(n, b) + d;
        if (da >= 0.0) kept.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) kept.push_back(a + (b - a) * (da / (da - db)));
    }
    return kept;
}

// The cone of rays from p that meet the box: the half-spaces through p and
// each box edge that hold the whole box (its silhouette's planes).
std::vector<glm::dvec4> box_cone(glm::dvec3 p) {
    std::array<glm::dvec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        corners[i] = {i & 1 ? box_hi.x : box_lo.x, i & 2 ? box_hi.y : box_lo.y, i & 4 ? box_hi.z : box_lo.z};
    }
    std::vector<glm::dvec4> planes;
    for (int i = 0; i < 8; ++i) {
        for (int bit = 1; bit < 8; bit <<= 1) {
            if (i & bit) continue;
            const glm::dvec3 a = corners[i], b = corners[i | bit];
            glm::dvec3 n = glm::cross(a - p, b - p);
            if (glm::length(n) < 1e-12) continue;
            n = glm::normalize(n);
            double lo = 0.0, hi = 0.0;
            for (const glm::dvec3& c : corners) {
                lo = std::min(lo, glm::dot(n, c - p));
                hi = std::max(hi, glm::dot(n, c - p));
            }
            if (lo >= -1e-12) planes.push_back({n, -glm::dot(n, p)});
            else if (hi <= 1e-12) planes.push_back({-n, glm::dot(n, p)});
        }
    }
    return planes;
}

// Cosine-weighted solid angle of a convex polygon seen from p with normal n
// (Lambert's formula; every corner lies above p's tangent plane here).
double form_factor(const std::vector<glm::dvec3>& polygon, glm::dvec3 p, glm::dvec3 n) {
    double sum = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec3 a = polygon[i] - p, b = polygon[(i + 1) % polygon.size()] - p;
        const glm::dvec3 c = glm::cross(a, b);
        const double s = glm::length(c);
        if (s > 0.0) sum += std::atan2(s, glm::dot(a, b)) * glm::dot(n, c) / s;
    }
    return 0.5 * std::abs(sum);
}

// The share of the emitter that floor point p sees past the box: the
// emitter's square clipped to the box's cone from p is the hidden part.
double exact_visible_share(glm::dvec3 p) {
    const double y = huge_height;
    std::vector<glm::dvec3> hidden = {{-huge_half, y, -huge_half}, {huge_half, y, -huge_half},
                                      {huge_half, y, huge_half}, {-huge_half, y, huge_half}};
    const std::vector<glm::dvec3> whole = hidden;
    for (const glm::dvec4& plane : box_cone(p)) {
        hidden = clip(hidden, glm::dvec3(plane), plane.w);
        if (hidden.size() < 3) return 1.0;
    }
    const glm::dvec3 up(0.0, 1.0, 0.0);
    return 1.0 - form_factor(hidden, p, up) / form_factor(whole, p, up);
}

// The share of the irradiance at floor point p that the single heaviest of
// soft's sample points carries: each stands for an equal part of the
// emitter's area, weighted by cos cos / d^2 = h^2 / d^4 (the emitter is
// parallel to the floor). Under a light much wider than its height, the
// points overhead outweigh the rest: soft's profile then moves in steps that
// large when one of them is hidden.
double heaviest_sample_share(const std::vector<glm::vec3>& samples, glm::dvec3 p) {
    double sum = 0.0, heaviest = 0.0;
    for (const glm::vec3& sample : samples) {
        const glm::dvec3 d = glm::dvec3(sample) - p;
        const double d2 = glm::dot(d, d), w = d.y * d.y / (d2 * d2);
        sum += w;
        heaviest = std::max(heaviest, w);
    }
    return heaviest / sum;
}

struct SoftProfile {
    std::size_t outside = 0;           // pixels where soft is not within [0, phong]
    std::size_t unoccluded = 0;        // floor pixels that see the whole emitter
    double unoccluded_error = 0.0;     // there: largest |share - 1|
    std::size_t shadow_pixels = 0;     // floor pixels of which the box hides some of the emitter
    double mean_error = 0.0, worst_error = 0.0;  // there: |share - exact share|
    double worst_error_weight = 0.0;   // the heaviest sample point's share at the worst error's pixel
    // The largest step of the share between neighbouring floor pixels, beyond
    // the exact share's step, and the heaviest sample point's share there.
    double worst_step = 0.0, worst_step_weight = 0.0;
    // The largest error and step beyond the heaviest point's share there.
    double error_excess = 0.0, step_excess = 0.0;
};

// soft's share of the light (soft / phong) on the floor against the exact one.
SoftProfile soft_profile(HardCase& huge, const render::FrameResult& soft, std::uint32_t samples) {
    const auto& truth = huge.truth();
    const std::vector<glm::vec3> points = lighting::area_light_samples(huge.scene().lights.front().triangles, samples);
    SoftProfile profile;
    std::vector<double> share(truth.size(), -1.0), exact(truth.size(), -1.0), heaviest(truth.size(), 0.0);
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const glm::vec3 s = rgb(soft, i), p = rgb(huge.phong(), i);
        if (glm::any(glm::lessThan(s, glm::vec3(0.0f))) || glm::any(glm::greaterThan(s, p))) ++profile.outside;
        if (truth[i].kind != PixelKind::receiver || truth[i].primitive != floor_primitive) continue;
        exact[i] = exact_visible_share(truth[i].position);
        share[i] = double(s.r) / double(p.r);
        heaviest[i] = heaviest_sample_share(points, truth[i].position);
        if (exact[i] == 1.0) {
            profile.unoccluded_error = std::max(profile.unoccluded_error, std::abs(share[i] - 1.0));
            ++profile.unoccluded;
            continue;
        }
        const double e = std::abs(share[i] - exact[i]);
        profile.mean_error += e;
        if (e > profile.worst_error) profile.worst_error = e, profile.worst_error_weight = heaviest[i];
        profile.error_excess = std::max(profile.error_excess, e - heaviest[i]);
        ++profile.shadow_pixels;
    }
    if (profile.shadow_pixels) profile.mean_error /= double(profile.shadow_pixels);
    const glm::uvec2 size = image_size;
    for (std::uint32_t y = 0; y < size.y; ++y) {
        for (std::uint32_t x = 0; x < size.x; ++x) {
            const std::size_t i = std::size_t(y) * size.x + x;
            for (const std::size_t j : {i + 1, i + size.x}) {
                if ((j == i + 1 && x + 1 == size.x) || j >= truth.size() || share[i] < 0.0 || share[j] < 0.0) continue;
                const double step = std::abs((share[i] - share[j]) - (exact[i] - exact[j]));
                const double weight = std::max(heaviest[i], heaviest[j]);
                if (step > profile.worst_step) profile.worst_step = step, profile.worst_step_weight = weight;
                profile.step_excess = std::max(profile.step_excess, step - weight);
            }
        }
    }
    return profile;
}

// A ceiling-sized emitter: every technique stays finite, the exact
// unoccluded irradiance is right, hard shadows from the emitter's centre
// without acne, and soft's shadow stays within [0, phong], close to the exact
// share on average. Its steps are those of its sample points: each stands
// for an equal area, but under a light this much wider than its height the
// few points overhead carry most of the light (h^2 / d^4), so hiding one
// moves the share by as much.
TEST_F(LightSize, HugeAreaLight) {
    HardCase huge("area_light_huge", load_scene("scenes/hard/area_light_huge.gltf"));
    ASSERT_EQ(huge.scene().lights.front().type, scene::LightType::area);

    // Every technique stays finite.
    std::size_t bad = bad_values(huge.phong()) + bad_values(huge.hard()) + bad_values(huge.seed()) +
                      bad_values(huge.soft());
    for (const render::Technique technique : {render::Technique::pcf, render::Technique::pcss}) {
        bad += bad_values(render_checked(huge.scene(), huge.settings(technique)));
    }
    render::RenderSettings dense = huge.settings(render::Technique::soft);
    dense.light_samples = 64;
    const render::FrameResult soft_64 = render_checked(huge.scene(), dense);
    bad += bad_values(soft_64);
    huge.report("NaN/Inf/negative values over phong, hard, seed, soft (16 and 64 light samples), pcf and pcss: " +
                std::to_string(bad) + " (limit 0)");
    EXPECT_EQ(bad, 0u);

    // phong where the box hides nothing: the closed form of the rectangle.
    const auto& truth = huge.truth();
    std::size_t unoccluded = 0;
    double worst_irradiance = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind != PixelKind::receiver || truth[i].primitive != floor_primitive) continue;
        if (exact_visible_share(truth[i].position) != 1.0) continue;
        // phong is albedo / pi times the irradiance.
        const double expected = white_albedo / std::numbers::pi * exact_unoccluded_irradiance(truth[i].position);
        worst_irradiance = std::max(worst_irradiance, std::abs(double(rgb(huge.phong(), i).r) - expected) / expected);
        ++unoccluded;
    }
    huge.report("floor that sees all of the emitter: " + std::to_string(unoccluded) +
                " pixels; phong against the rectangle's closed-form irradiance: worst relative error " +
                number("%.2e", worst_irradiance) + " (limit 1e-4)");
    EXPECT_GT(unoccluded, 500u) << "the camera sees floor far from the box";
    EXPECT_LT(worst_irradiance, 1e-4);

    for (const std::uint32_t samples : {16u, 64u}) {
        const SoftProfile soft = soft_profile(huge, samples == 16 ? huge.soft() : soft_64, samples);
        huge.report("soft, " + std::to_string(samples) + " light samples: outside [0, phong] " +
                    std::to_string(soft.outside) + " pixels (limit 0); where the floor sees all of the emitter " +
                    "its share differs from 1 by " + number("%.1e", soft.unoccluded_error) +
                    " at most (limit 1e-5)");
        huge.report("soft, " + std::to_string(samples) + " light samples, over the " +
                    std::to_string(soft.shadow_pixels) + " floor pixels of the box's shadow: share against the " +
                    "exact one, mean error " + number("%.4f", soft.mean_error) + " (limit 0.01), worst " +
                    number("%.3f", soft.worst_error) + " where one sample point carries " +
                    number("%.3f", soft.worst_error_weight) + " of the light; largest step between neighbouring " +
                    "pixels beyond the exact one's " + number("%.3f", soft.worst_step) + " where one point carries " +
                    number("%.3f", soft.worst_step_weight) + "; errors and steps exceed one point's share by " +
                    number("%.3f", std::max(0.0, soft.error_excess)) + " and " +
                    number("%.3f", std::max(0.0, soft.step_excess)) + " at most (limit 0.05)");
        EXPECT_EQ(soft.outside, 0u);
        EXPECT_LT(soft.unoccluded_error, 1e-5);
        EXPECT_GT(soft.shadow_pixels, 2000u) << "the camera sees the box's shadow";
        EXPECT_LT(soft.mean_error, 0.01);
        // The staircase of the sample points: no error and no step larger
        // than one point's share of the light (and a filtered texel's ramp).
        EXPECT_LT(soft.error_excess, 0.05);
        EXPECT_LT(soft.step_excess, 0.05);
    }
    huge.expect_common_properties();

    // hard from close by, where its shadow from the emitter's centre (a ring
    // 0.25 wide around the box's base) covers many pixels. The box's sides
    // see the emitter but not its centre: hard (and the truth's
    // segment to the centre, which skips the box itself) do not judge them.
    scene::Scene scene = load_scene("scenes/hard/area_light_huge.gltf");
    scene.camera.position = glm::vec3(1.3f, 1.6f, 1.5f);
    scene.camera.forward = glm::normalize(glm::vec3(0.4f, 0.0f, 0.5f) - scene.camera.position);
    const glm::vec3 right = glm::normalize(glm::cross(scene.camera.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    scene.camera.up = glm::cross(right, scene.camera.forward);
    HardCase close("area_light_huge close to the box", std::move(scene));
    const render::LightView view = close.light_view();
    close.report("hard's map: " + std::to_string(view.layers()) + " layer(s), " + std::to_string(view.map_size) +
                 " texels across, near " + number("%.3g", view.near) + ", far " + number("%.3g", view.far));
    const ShadowErrors hard = close.shadow_errors(edge_band_texels, [](const PixelTruth& pixel) {
        return pixel.primitive == floor_primitive || pixel.position.y > 1.0f - 1e-4f;  // the floor, the box's top
    });
    close.report("hard, the floor and the box's top: " + hard.describe(edge_band_texels) + " (limits 0 and 0)");
    EXPECT_GT(hard.lit, 1000u);
    EXPECT_GT(hard.shadowed, 300u) << "the box's shadow from the emitter's centre";
    EXPECT_EQ(hard.acne, 0u);
    EXPECT_EQ(hard.leaks, 0u);
    close.expect_common_properties();
}

}  // namespace
}  // namespace xilight::hard
