// The display transform of 8-bit outputs: exposure, then a tone curve.
#include "image/display.hpp"
#include "image/image_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace xilight::image {
namespace {

TEST(Display, NoneWithoutExposureIsTheRadianceItself) {
    const Display display;
    for (float v : {0.0f, 0.01f, 0.5f, 1.0f, 3.0f, 1e6f}) EXPECT_EQ(display_linear(glm::vec3(v), display), glm::vec3(v));
    EXPECT_EQ(display_linear(glm::vec3(-1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f), display),
              glm::vec3(0.0f, 0.0f, 2.0f));
}

TEST(Display, ExposureScalesByPowersOfTwo) {
    EXPECT_EQ(display_linear(glm::vec3(0.25f), {.exposure = 2.0f}), glm::vec3(1.0f));
    EXPECT_EQ(display_linear(glm::vec3(0.25f), {.exposure = -1.0f}), glm::vec3(0.125f));
}

// The specification's properties: dark and mid colours pass with only the
// small offset taken off (hue kept), highlights are compressed below 1 and
// desaturate towards white, and the curve is monotonic.
TEST(Display, KhronosNeutralKeepsBaseColoursAndCompressesHighlights) {
    const Display neutral{.curve = ToneCurve::khr_neutral};
    const glm::vec3 base(0.5f, 0.3f, 0.2f);
    const glm::vec3 shown = display_linear(base, neutral);
    EXPECT_NEAR(shown.r - shown.g, base.r - base.g, 1e-6f) << "below the shoulder only the offset is taken off";
    EXPECT_NEAR(shown.r, 0.5f - 0.04f, 1e-6f);
    float previous = 0.0f;
    for (float v = 0.0f; v < 1000.0f; v = v * 1.5f + 0.01f) {
        const float out = display_linear(glm::vec3(v), neutral).r;
        EXPECT_GE(out, previous) << v;
        EXPECT_LT(out, 1.0f) << v;
        previous = out;
    }
    const glm::vec3 bright = display_linear(glm::vec3(40.0f, 4.0f, 4.0f), neutral);
    EXPECT_GT(bright.g / bright.r, 4.0f / 40.0f) << "a compressed highlight moves towards white";
}

TEST(Display, AcesStaysInRangeAndIsMonotonic) {
    const Display aces{.curve = ToneCurve::aces};
    float previous = -1.0f;
    for (float v = 0.0f; v < 1000.0f; v = v * 1.5f + 0.01f) {
        const float out = display_linear(glm::vec3(v), aces).r;
        EXPECT_GE(out, previous) << v;
        EXPECT_LE(out, 1.0f) << v;
        previous = out;
    }
    EXPECT_EQ(display_linear(glm::vec3(0.0f), aces), glm::vec3(0.0f));
}

TEST(Display, ClippedFractionCountsPixelsThatEncodeA255) {
    // Four pixels: dark, just below white, white, far above.
    const std::vector<float> rgba = {0.1f, 0.1f, 0.1f, 1.0f, 0.98f, 0.5f, 0.5f, 1.0f,
                                     1.0f, 0.2f, 0.2f, 1.0f, 50.0f, 50.0f, 50.0f, 1.0f};
    EXPECT_DOUBLE_EQ(clipped_fraction(rgba, {}), 0.5);
    EXPECT_DOUBLE_EQ(clipped_fraction(rgba, {.exposure = -6.0f}), 0.0);
    EXPECT_DOUBLE_EQ(clipped_fraction(rgba, {.curve = ToneCurve::khr_neutral}), 0.25) << "only the far highlight";
    EXPECT_DOUBLE_EQ(clipped_fraction({}, {}), 0.0);
}

TEST(Display, NamesRoundTrip) {
    for (ToneCurve c : {ToneCurve::none, ToneCurve::khr_neutral, ToneCurve::aces})
        EXPECT_EQ(parse_tone_curve(tone_curve_name(c)), c);
    EXPECT_FALSE(parse_tone_curve("reinhard"));
}

}  // namespace
}  // namespace xilight::image
