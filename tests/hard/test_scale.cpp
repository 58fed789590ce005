// The Cornell box at scale 1e-3 and 1e4 (vertices, camera and its clip
// planes; radiance does not depend on the unit of length) renders the image
// it renders at scale 1. Every length the renderer derives (light frustum,
// texel size, bias, default radius r) must scale with it, and the default
// ambient term must not change.
#include "hard_case.hpp"
#include "lighting/ambient.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace xilight::hard {
namespace {

// Pixels may differ by float rounding, and a shadow edge may move by a pixel
// where rounding tips a texel's test the other way.
constexpr float pixel_tolerance = 1e-4f;          // relative to the image's brightest value
constexpr double differing_pixels_limit = 0.001;  // fraction of the image

struct Difference {
    std::size_t differing = 0;  // pixels with a channel beyond the tolerance
    float largest = 0.0f;       // relative to the brightest value
};

Difference compare(const render::FrameResult& a, const render::FrameResult& b) {
    const float brightest = *std::max_element(a.rgba.begin(), a.rgba.end());
    Difference d;
    for (std::size_t i = 0; i < a.rgba.size() / 4; ++i) {
        float worst = 0.0f;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.rgba[4 * i + c] - b.rgba[4 * i + c]) / brightest);
        d.largest = std::max(d.largest, worst);
        d.differing += worst > pixel_tolerance;
    }
    return d;
}

void check_scaled(const std::string& file, float factor) {
    HardCase unit("cornell_box", load_scene("scenes/cornell_box.gltf"));
    HardCase scaled(file, load_scene("scenes/hard/" + file + ".gltf"));

    const glm::vec3 ambient_unit = lighting::default_ambient_irradiance(unit.scene());
    const glm::vec3 ambient_scaled = lighting::default_ambient_irradiance(scaled.scene());
    const float ambient_change = glm::length(ambient_scaled - ambient_unit) / glm::length(ambient_unit);
    scaled.report("default ambient irradiance changes by " + number("%.2g", ambient_change) + " (limit 1e-5)");
    EXPECT_LT(ambient_change, 1e-5f);

    const render::LightView a = unit.light_view(), b = scaled.light_view();
    const float near_change = std::abs(b.near / (a.near * factor) - 1.0f);
    const float far_change = std::abs(b.far / (a.far * factor) - 1.0f);
    scaled.report("light frustum near and far change by " + number("%.2g", near_change) + " and " +
                  number("%.2g", far_change) + " beyond the scale (limit 1e-4)");
    EXPECT_LT(near_change, 1e-4f);
    EXPECT_LT(far_change, 1e-4f);

    const std::size_t pixels = unit.phong().rgba.size() / 4;
    for (const auto& [technique, first, second] :
         {std::tuple{"phong", &unit.phong(), &scaled.phong()}, std::tuple{"hard", &unit.hard(), &scaled.hard()},
          std::tuple{"seed", &unit.seed(), &scaled.seed()}}) {
        const Difference d = compare(*first, *second);
        char text[200];
        std::snprintf(text, sizeof text,
                      "%s: %zu of %zu pixels (%.3f%%) differ from scale 1 by more than %g of the brightest value "
                      "(limit %.1f%%); largest difference %.2g",
                      technique, d.differing, pixels, 100.0 * double(d.differing) / double(pixels),
                      double(pixel_tolerance), 100.0 * differing_pixels_limit, double(d.largest));
        scaled.report(text);
        EXPECT_LE(double(d.differing), differing_pixels_limit * double(pixels)) << technique;
    }
    scaled.expect_common_properties();
}

using Scale = HardCaseTest;

TEST_F(Scale, CornellBoxAtOneThousandth) { check_scaled("cornell_scale_1e-3", 1e-3f); }
TEST_F(Scale, CornellBoxTenThousandTimes) { check_scaled("cornell_scale_1e4", 1e4f); }

}  // namespace
}  // namespace xilight::hard
