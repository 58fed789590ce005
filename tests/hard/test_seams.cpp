// Closed rooms of separate single-sided quads lit only from outside
// (scenes/seams/, scripts/make_seam_scenes.py): no pixel may show direct light
// outside the patch that the light throws through the opening, for every
// technique, light type and multisampling level. Where two quads meet, a
// shadow test that lets light through shows thin lit lines along the room's
// outline; a multisampled pixel that a seam crosses is shaded on each quad
// at its own centroid, so 4x MSAA judges points within a fraction of a
// pixel of every seam.
#include "ground_truth.hpp"
#include "hard_case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

namespace xilight::hard {
namespace {

// Where the truth looks inside a pixel: its centre and the four positions of
// Vulkan's standard 4x sample pattern, so that what any sample sees is known.
constexpr std::array<glm::dvec2, 5> sample_positions{
    glm::dvec2(0.5, 0.5), glm::dvec2(0.375, 0.125), glm::dvec2(0.875, 0.375), glm::dvec2(0.125, 0.625),
    glm::dvec2(0.625, 0.875)};

// Pixels this close (in pixels) to one that sees the light are not judged:
// filtered shadow edges and penumbrae are a few shadow-map texels wide,
// under a pixel at this image size.
constexpr int patch_margin_pixels = 2;

// A pixel is lit when it is brighter than this share of the brightest.
constexpr float lit_fraction = 1e-3f;

// Points that stand for the light: a punctual light's position, a sun's
// direction (reached from far along it), or a grid of 15 points on each of an
// area light's triangles, its corners and edges included.
struct LightPoints {
    bool directional = false;
    glm::dvec3 travel{0.0};
    std::vector<glm::dvec3> points;
};

LightPoints light_points(const scene::Scene& scene) {
    const scene::Light& light = scene.lights.front();
    LightPoints result;
    if (light.type == scene::LightType::directional) {
        result.directional = true;
        result.travel = glm::normalize(glm::dvec3(light.direction));
    } else if (light.type == scene::LightType::area) {
        constexpr int steps = 4;
        for (std::size_t t = 0; t + 2 < light.triangles.size(); t += 3) {
            const glm::dvec3 a = light.triangles[t], b = light.triangles[t + 1], c = light.triangles[t + 2];
            for (int i = 0; i <= steps; ++i) {
                for (int j = 0; i + j <= steps; ++j) {
                    result.points.push_back(a + (b - a) * (double(i) / steps) + (c - a) * (double(j) / steps));
                }
            }
        }
    } else {
        result.points.push_back(light.position);
    }
    return result;
}

// Whether the point (on `primitive`, normal n) sees any of the light's points.
bool reached(const RayCaster& caster, const LightPoints& light, double reach, glm::dvec3 point, glm::dvec3 n,
             std::size_t primitive) {
    if (light.directional) {
        return glm::dot(n, -light.travel) > 0.0 && !caster.occluded(point, point - light.travel * reach, primitive);
    }
    return std::any_of(light.points.begin(), light.points.end(), [&](const glm::dvec3& at) {
        return glm::dot(n, at - point) > 0.0 && !caster.occluded(point, at, primitive);
    });
}

enum class Judged { dark, near_light, not_judged };

// Per pixel: dark (every sample's point is hidden from the light, and so are
// those of the pixels within patch_margin_pixels), near the light's patch,
// or not judged (the camera sees past the room, or an emitter).
std::vector<Judged> dark_pixels(const scene::Scene& scene) {
    const RayCaster caster(scene);
    const LightPoints light = light_points(scene);
    const double reach = 4.0 * glm::length(glm::dvec3(scene.bounds.extent())) + 1.0;
    const glm::dvec3 eye = scene.camera.position;
    const glm::ivec2 size(image_size);
    std::vector<Judged> judged(std::size_t(size.x) * size.y, Judged::dark);
    std::vector<bool> sees_light(judged.size(), false);
    for (int y = 0; y < size.y; ++y) {
        for (int x = 0; x < size.x; ++x) {
            const std::size_t pixel = std::size_t(y) * size.x + x;
            for (const glm::dvec2& at : sample_positions) {
                const glm::dvec3 ray = camera_ray(scene, image_size, x + at.x, y + at.y);
                const auto hit = caster.camera_hit(eye, ray);
                if (!hit || scene.materials.at(scene.primitives[hit->primitive].material).is_emissive()) {
                    judged[pixel] = Judged::not_judged;
                    continue;
                }
                if (reached(caster, light, reach, eye + ray * hit->distance, hit->normal, hit->primitive)) {
                    sees_light[pixel] = true;
                }
            }
        }
    }
    for (int y = 0; y < size.y; ++y) {
        for (int x = 0; x < size.x; ++x) {
            if (!sees_light[std::size_t(y) * size.x + x]) continue;
            for (int v = std::max(0, y - patch_margin_pixels); v <= std::min(size.y - 1, y + patch_margin_pixels); ++v) {
                for (int u = std::max(0, x - patch_margin_pixels); u <= std::min(size.x - 1, x + patch_margin_pixels); ++u) {
                    Judged& j = judged[std::size_t(v) * size.x + u];
                    if (j == Judged::dark) j = Judged::near_light;
                }
            }
        }
    }
    return judged;
}

float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

using Case = std::tuple<const char*, render::Technique>;

class SeamsStayDark : public HardCaseTest, public ::testing::WithParamInterface<Case> {};

TEST_P(SeamsStayDark, OutsideTheLightsPatch) {
    const auto [name, technique] = GetParam();
    const scene::Scene scene = load_scene(std::string("scenes/seams/") + name + ".gltf");
    const std::vector<Judged> judged = dark_pixels(scene);
    const auto dark = std::count(judged.begin(), judged.end(), Judged::dark);
    ASSERT_GT(dark, std::ptrdiff_t(judged.size() / 2)) << "most of the room is out of the light";
    for (const std::uint32_t msaa : {1u, 4u}) {
        render::RenderSettings settings;
        settings.technique = technique;
        settings.size = image_size;
        settings.indirect = render::Indirect::none;  // direct light only: zero wherever it does not reach
        settings.msaa = msaa;
        const render::FrameResult frame = render_checked(scene, settings);
        float brightest = 0.0f;
        for (std::size_t i = 0; i < judged.size(); ++i) {
            if (judged[i] != Judged::not_judged) brightest = std::max(brightest, luminance(rgb(frame, i)));
        }
        std::size_t lit_in_patch = 0, lit_outside = 0;
        for (std::size_t i = 0; i < judged.size(); ++i) {
            if (judged[i] == Judged::not_judged || luminance(rgb(frame, i)) <= lit_fraction * brightest) continue;
            (judged[i] == Judged::dark ? lit_outside : lit_in_patch)++;
        }
        std::printf("[%s %s msaa %u] %zu dark pixels: %zu lit (limit 0); %zu lit in the light's patch\n", name,
                    std::string(render::technique_name(technique)).c_str(), msaa, std::size_t(dark), lit_outside, lit_in_patch);
        EXPECT_GT(lit_in_patch, 20u) << "the light reaches the room through its opening";
        EXPECT_EQ(lit_outside, 0u) << "pixels lit outside the light's patch at --msaa " << msaa;
        EXPECT_EQ(bad_values(frame), 0u) << "NaN, infinite or negative values";
    }
}

constexpr const char* scenes[] = {"box_sun", "box_point", "box_spot", "box_area",
                                  "hall_sun", "hall_point", "hall_spot", "hall_area"};

INSTANTIATE_TEST_SUITE_P(EveryLightAndTechnique, SeamsStayDark,
                         ::testing::Combine(::testing::ValuesIn(scenes),
                                            ::testing::Values(render::Technique::hard, render::Technique::soft,
                                                              render::Technique::pcf, render::Technique::pcss,
                                                              render::Technique::seed)),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             return std::string(std::get<0>(info.param)) + "_" + std::string(
                                    render::technique_name(std::get<1>(info.param)));
                         });

}  // namespace
}  // namespace xilight::hard
