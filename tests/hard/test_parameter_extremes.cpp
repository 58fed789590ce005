// The Cornell box at the ends of every parameter's range: N = 1 and N = 4096
// hemisphere samples, r = 0 and r far larger than the scene, a 1-texel shadow
// map and one larger than the device allows.
#include "hard_case.hpp"
#include "lighting/hemisphere.hpp"

#include <algorithm>
#include <cstdio>

namespace xilight::hard {
namespace {

constexpr std::uint32_t shadow_map = 512;

HardCase cornell_box() { return HardCase("cornell_box", load_scene("scenes/cornell_box.gltf"), shadow_map); }

// Pixels where `seed` is not between 0 and `phong`: ξ outside [0, 1].
std::size_t xi_outside_unit_interval(const render::FrameResult& seed, const render::FrameResult& phong) {
    std::size_t outside = 0;
    for (std::size_t i = 0; i < seed.rgba.size() / 4; ++i) {
        const glm::vec3 s = rgb(seed, i);
        outside += glm::any(glm::lessThan(s, glm::vec3(0.0f))) || glm::any(glm::greaterThan(s, rgb(phong, i)));
    }
    return outside;
}

void expect_sane(HardCase& box, const std::string& what, const render::FrameResult& seed) {
    const std::size_t bad = bad_values(seed), outside = xi_outside_unit_interval(seed, box.phong());
    box.report(what + ": NaN/Inf/negative values " + std::to_string(bad) + ", pixels with xi outside [0, 1] " +
               std::to_string(outside) + " (limits 0)");
    EXPECT_EQ(bad, 0u) << what;
    EXPECT_EQ(outside, 0u) << what;
}

using ParameterExtremes = HardCaseTest;

TEST_F(ParameterExtremes, OneSample) {
    HardCase box = cornell_box();
    render::RenderSettings settings = box.settings(render::Technique::seed);
    settings.samples = 1;
    const render::FrameResult seed = render_checked(box.scene(), settings);
    expect_sane(box, "N = 1", seed);
    // With one sample ξ is 0 or 1: seed is black (the emission) or phong.
    std::size_t between = 0;
    for (std::size_t i = 0; i < seed.rgba.size() / 4; ++i) {
        const glm::vec3 s = rgb(seed, i);
        between += s != rgb(box.phong(), i) && s != rgb(box.hard(), i);
    }
    box.report("N = 1: pixels neither in shadow nor lit: " + std::to_string(between) + " (limit 0)");
    EXPECT_EQ(between, 0u);
}

TEST_F(ParameterExtremes, MostSamples) {
    HardCase box = cornell_box();
    render::RenderSettings settings = box.settings(render::Technique::seed);
    settings.samples = lighting::max_hemisphere_samples;
    expect_sane(box, "N = " + std::to_string(settings.samples), render_checked(box.scene(), settings));
}

// docs/method.md: by eq. 3.16 taken literally, r = 0 gives ξ = 0 in shadow,
// so seed loses the ambient term there while hard keeps it. What holds:
// seed (r = 0) equals hard where lit, and hard without its ambient term
// (here: hard rendered with zero ambient) in shadow.
TEST_F(ParameterExtremes, ZeroRadiusIsHardWithoutAmbientInShadow) {
    HardCase box = cornell_box();
    const glm::vec3 ambient(1.0f, 0.5f, 0.25f);
    render::RenderSettings hard_settings = box.settings(render::Technique::hard);
    hard_settings.ambient = ambient;
    render::RenderSettings seed_settings = box.settings(render::Technique::seed);
    seed_settings.ambient = ambient;
    seed_settings.radius = 0.0f;
    const render::FrameResult hard = render_checked(box.scene(), hard_settings);
    const render::FrameResult seed = render_checked(box.scene(), seed_settings);
    std::size_t lit = 0, lit_differ = 0, shadowed = 0, shadow_differ = 0, near_edges = 0;
    const auto& truth = box.truth();
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i].kind == PixelKind::silhouette) continue;
        if (truth[i].kind == PixelKind::receiver && truth[i].edge_texels <= edge_band_texels) {
            ++near_edges;
            continue;
        }
        if (truth[i].kind == PixelKind::receiver && !truth[i].lit) {
            ++shadowed;
            shadow_differ += rgb(seed, i) != rgb(box.hard(), i);  // box.hard() has zero ambient
        } else {
            ++lit;
            lit_differ += rgb(seed, i) != rgb(hard, i);
        }
    }
    box.report("seed r=0 with ambient: differs from hard at " + std::to_string(lit_differ) + " of " +
               std::to_string(lit) + " lit pixels and from hard without ambient at " + std::to_string(shadow_differ) +
               " of " + std::to_string(shadowed) + " shadowed pixels (limits 0; " + std::to_string(near_edges) +
               " pixels near shadow edges not judged)");
    EXPECT_GT(shadowed, 500u);
    EXPECT_EQ(lit_differ, 0u);
    EXPECT_EQ(shadow_differ, 0u);
}

// Every sample lies far outside the light's frustum, where points count as
// lit: ξ = 1 and seed is phong exactly.
TEST_F(ParameterExtremes, RadiusLargerThanTheScene) {
    HardCase box = cornell_box();
    render::RenderSettings settings = box.settings(render::Technique::seed);
    settings.radius = 1e6f;
    const render::FrameResult seed = render_checked(box.scene(), settings);
    expect_sane(box, "r = 1e6", seed);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < seed.rgba.size() / 4; ++i) differ += rgb(seed, i) != rgb(box.phong(), i);
    box.report("r = 1e6: pixels differing from phong: " + std::to_string(differ) + " (limit 0)");
    EXPECT_EQ(differ, 0u);
}

TEST_F(ParameterExtremes, OneTexelShadowMap) {
    HardCase box("cornell_box map 1", load_scene("scenes/cornell_box.gltf"), 1);
    expect_sane(box, "shadow map 1x1, seed", box.seed());
    expect_sane(box, "shadow map 1x1, hard", box.hard());
    box.expect_common_properties();
}

TEST_F(ParameterExtremes, ShadowMapLargerThanTheDeviceIsClamped) {
    const std::uint32_t limit = device()->max_image_dimension();
    const scene::Scene scene = load_scene("scenes/cornell_box.gltf");
    render::RenderSettings settings;
    settings.technique = render::Technique::hard;
    settings.indirect = render::Indirect::none;
    settings.size = {8, 8};
    settings.shadow_map = limit + 1;
    const render::Renderer renderer(*device(), scene, settings);
    const auto& notes = renderer.notes();
    const bool noted = std::any_of(notes.begin(), notes.end(),
                                   [](const std::string& n) { return n.find("exceeds the device limit") != std::string::npos; });
    std::printf("[cornell_box] shadow map %u requested, %u used (device limit %u); note given: %s\n",
                settings.shadow_map, renderer.settings().shadow_map, limit, noted ? "yes" : "no");
    EXPECT_EQ(renderer.settings().shadow_map, limit);
    EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace xilight::hard
