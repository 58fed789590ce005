// Every light of a scene is rendered and shadowed by its own maps: a scene
// with an area light, a point light, a spot and a directional light at once
// (scenes/hard/several_lights.gltf), and a scene with more lights than a frame
// holds.
#include "hard_case.hpp"

#include "render/frame_uniforms.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::hard {
namespace {

using SeveralLights = HardCaseTest;

scene::Scene with_lights(scene::Scene scene, std::vector<scene::Light> lights) {
    scene.lights = std::move(lights);
    return scene;
}

// Pixels the light lights, in every channel.
std::size_t lit_pixels(const render::FrameResult& frame) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < frame.rgba.size() / 4; ++i)
        if (glm::all(glm::greaterThan(rgb(frame, i), glm::vec3(1e-4f)))) ++count;
    return count;
}

// Pixels where `dim` is below half of `bright` in every channel, and `bright` is lit.
std::size_t darker_pixels(const render::FrameResult& dim, const render::FrameResult& bright) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < dim.rgba.size() / 4; ++i) {
        const glm::vec3 a = rgb(dim, i), b = rgb(bright, i);
        if (glm::all(glm::greaterThan(b, glm::vec3(1e-4f))) && glm::all(glm::lessThan(a, 0.5f * b))) ++count;
    }
    return count;
}

// With indirect light off and no ambient, light adds up: the frame of all the
// lights is the sum of the frames of each light alone, to float rounding, for
// the thesis's techniques; each light lights a part of the floor and casts
// its own shadows there (the sum is exact: the frame adds the lights' terms in
// the same order).
TEST_F(SeveralLights, TheFrameOfAllLightsIsTheSumOfEachLightsFrame) {
    const scene::Scene scene = load_scene("scenes/hard/several_lights.gltf");
    ASSERT_EQ(scene.lights.size(), 4u);
    const HardCase settings_of("several_lights", scene);
    for (const render::Technique technique : {render::Technique::hard, render::Technique::seed}) {
        SCOPED_TRACE(render::technique_name(technique));
        const render::RenderSettings settings = settings_of.settings(technique);
        const render::FrameResult together = render_checked(scene, settings);
        std::vector<float> sum(together.rgba.size(), 0.0f);
        for (const scene::Light& light : scene.lights) {
            SCOPED_TRACE(light.name);
            const scene::Scene alone = with_lights(scene, {light});
            const render::FrameResult frame = render_checked(alone, settings);
            render::RenderSettings unshadowed = settings;
            unshadowed.technique = render::Technique::phong;
            const render::FrameResult phong = render_checked(alone, unshadowed);
            const std::size_t lit = lit_pixels(phong);
            const std::size_t shadowed = darker_pixels(frame, phong);
            settings_of.report(std::string(render::technique_name(technique)) + ", " + light.name + ": lights " +
                               std::to_string(lit) + " pixels, shadows " + std::to_string(shadowed) + " of them");
            EXPECT_GT(lit, 2000u) << "the light lights part of the floor";
            // seed's penumbrae lighten the shadows' edges: hard shows them whole.
            if (technique == render::Technique::hard) {
                EXPECT_GT(shadowed, 100u) << "the light casts shadows of its own";
            }
            for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += frame.rgba[i];
        }
        float worst = 0.0f;
        for (std::size_t i = 0; i < sum.size(); i += 4) {
            for (std::size_t c = 0; c < 3; ++c) {
                const float scale = std::max({std::abs(sum[i + c]), std::abs(together.rgba[i + c]), 1e-3f});
                worst = std::max(worst, std::abs(sum[i + c] - together.rgba[i + c]) / scale);
            }
        }
        settings_of.report(std::string(render::technique_name(technique)) +
                           ": largest relative difference between the frame and the sum of the lights' frames " +
                           number("%.2g", worst) + " (limit 1e-5)");
        EXPECT_LT(worst, 1e-5f);
    }
}

// A frame holds max_lights lights; a scene with more renders its first
// max_lights and says which it left out.
TEST_F(SeveralLights, LightsBeyondTheFramesCapacityAreNamedInANote) {
    scene::Scene scene = load_scene("scenes/hard/several_lights.gltf");
    const scene::Light point = scene.lights.at(1);
    while (scene.lights.size() < static_cast<std::size_t>(render::max_lights) + 2) {
        scene.lights.push_back(point);
        scene.lights.back().name = "extra " + std::to_string(scene.lights.size());
    }
    HardCase many("several_lights with " + std::to_string(scene.lights.size()) + " lights", scene);
    const render::Renderer renderer(*device(), scene, many.settings(render::Technique::hard));
    EXPECT_EQ(renderer.light_views().size(), static_cast<std::size_t>(render::max_lights));
    const std::vector<std::string>& notes = renderer.notes();
    const bool named = std::any_of(notes.begin(), notes.end(), [&](const std::string& note) {
        return note.find("'" + scene.lights[render::max_lights].name + "', '" + scene.lights.back().name + "'") !=
               std::string::npos;
    });
    EXPECT_TRUE(named) << "a note names the lights left out";
}

}  // namespace
}  // namespace xilight::hard
