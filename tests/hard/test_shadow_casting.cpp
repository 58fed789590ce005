// A light that shadows nothing gets no shadow maps and no passes
// (lighting/shadow_casting.hpp), in a frame of its own and beside a light
// that casts shadows (scenes/hard/unshadowed_light.gltf: two cubes, a point
// light between them that can shadow nothing, one beside them whose first
// cube shadows the second).
#include "hard_case.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::hard {
namespace {

using UnshadowedLight = HardCaseTest;

constexpr render::Technique shadowing_techniques[] = {render::Technique::hard, render::Technique::seed,
                                                     render::Technique::soft, render::Technique::pcf,
                                                     render::Technique::pcss};

scene::Scene with_lights(scene::Scene scene, std::vector<scene::Light> lights) {
    scene.lights = std::move(lights);
    return scene;
}

std::vector<std::string> shadow_passes(const render::FrameResult& frame) {
    std::vector<std::string> names;
    for (const auto& p : frame.pass_ms)
        if (p.pass.starts_with("shadow_") || p.pass == "combine") names.push_back(p.pass);
    return names;
}

// Alone, the light between the cubes renders with no shadow pass, and every
// technique's frame is phong's, bit for bit: nothing is in its shadow, and no
// map can put acne on it. With probes too, under validation.
TEST_F(UnshadowedLight, ALightThatShadowsNothingHasNoPassesAndLightsEveryPoint) {
    const scene::Scene two_lights = load_scene("scenes/hard/unshadowed_light.gltf");
    const scene::Scene scene = with_lights(two_lights, {two_lights.lights.at(0)});
    HardCase between("unshadowed_light, the light between the cubes", scene);
    const render::FrameResult& phong = between.phong();
    for (const render::Technique technique : shadowing_techniques) {
        SCOPED_TRACE(render::technique_name(technique));
        const render::Renderer renderer(*device(), scene, between.settings(technique));
        EXPECT_FALSE(renderer.light_views().at(0).has_maps());
        const render::FrameResult frame = render_checked(scene, between.settings(technique));
        EXPECT_EQ(shadow_passes(frame), std::vector<std::string>{});
        EXPECT_TRUE(frame.rgba == phong.rgba) << "the frame is phong's";
    }
    render::RenderSettings probes = between.settings(render::Technique::soft);
    probes.indirect = render::Indirect::probes;
    const render::FrameResult with_probes = render_checked(scene, probes);
    EXPECT_EQ(shadow_passes(with_probes), std::vector<std::string>{});
    EXPECT_EQ(bad_values(with_probes), 0u);
    between.report("no shadow pass for any technique; every frame equals phong's bit for bit");
}

// Beside a light with maps, the light without them still lights every point
// it faces: the frame of both is the sum of each light's frame alone, and
// only the second light's passes are in the graph.
TEST_F(UnshadowedLight, ALightWithoutMapsAddsUpWithALightThatCastsShadows) {
    const scene::Scene scene = load_scene("scenes/hard/unshadowed_light.gltf");
    ASSERT_EQ(scene.lights.size(), 2u);
    HardCase both("unshadowed_light", scene);
    for (const render::Technique technique : shadowing_techniques) {
        SCOPED_TRACE(render::technique_name(technique));
        const render::RenderSettings settings = both.settings(technique);
        const render::Renderer renderer(*device(), scene, settings);
        EXPECT_FALSE(renderer.light_views().at(0).has_maps());
        EXPECT_TRUE(renderer.light_views().at(1).has_maps());
        const render::FrameResult together = render_checked(scene, settings);
        for (const std::string& pass : shadow_passes(together)) {
            EXPECT_TRUE(pass == "combine" || pass.ends_with("_light1")) << pass << " is not the shadowing light's";
        }
        EXPECT_FALSE(shadow_passes(together).empty());
        const render::FrameResult first = render_checked(with_lights(scene, {scene.lights[0]}), settings);
        const render::FrameResult second = render_checked(with_lights(scene, {scene.lights[1]}), settings);
        render::RenderSettings unshadowed = settings;
        unshadowed.technique = render::Technique::phong;
        const render::FrameResult second_unshadowed = render_checked(with_lights(scene, {scene.lights[1]}), unshadowed);
        float worst = 0.0f;
        std::size_t shadowed = 0;
        for (std::size_t i = 0; i < together.rgba.size(); i += 4) {
            for (std::size_t c = 0; c < 3; ++c) {
                const float sum = first.rgba[i + c] + second.rgba[i + c];
                const float scale = std::max({std::abs(sum), std::abs(together.rgba[i + c]), 1e-3f});
                worst = std::max(worst, std::abs(sum - together.rgba[i + c]) / scale);
            }
            if (second.rgba[i] < 0.5f * second_unshadowed.rgba[i]) ++shadowed;
        }
        both.report(std::string(render::technique_name(technique)) +
                    ": largest relative difference between the frame and the sum of its lights' frames " +
                    number("%.2g", worst) + " (limit 1e-5); the second light shadows " + std::to_string(shadowed) +
                    " pixels");
        EXPECT_LT(worst, 1e-5f);
        EXPECT_GT(shadowed, 100u) << "the first cube shadows the second";
    }
}

}  // namespace
}  // namespace xilight::hard
