#include "image/display.hpp"

#include "image/image_io.hpp"

#include <algorithm>
#include <cmath>

namespace xilight::image {
namespace {

// Khronos PBR Neutral (github.com/KhronosGroup/ToneMapping, PBR_Neutral's
// specification): subtract a small offset that keeps dark colours' hue, then
// compress the peak channel above K_s towards 1 and desaturate towards white
// as it is compressed.
glm::vec3 khr_neutral(glm::vec3 c) {
    constexpr float f90 = 0.04f;
    constexpr float ks = 0.8f - f90;
    constexpr float kd = 0.15f;
    const float x = std::min({c.r, c.g, c.b});
    const float offset = x <= 2.0f * f90 ? x - x * x / (4.0f * f90) : f90;
    c -= offset;
    const float peak = std::max({c.r, c.g, c.b});
    if (peak <= ks) return c;
    const float compressed = 1.0f - (1.0f - ks) * (1.0f - ks) / (peak + 1.0f - 2.0f * ks);
    const float g = 1.0f / (kd * (peak - compressed) + 1.0f);
    return c * (compressed / peak) * g + glm::vec3(compressed) * (1.0f - g);
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the
// ACES reference rendering and output transforms, per channel.
glm::vec3 aces(glm::vec3 c) {
    const glm::vec3 mapped = (c * (2.51f * c + 0.03f)) / (c * (2.43f * c + 0.59f) + 0.14f);
    return glm::clamp(mapped, 0.0f, 1.0f);
}

}  // namespace

std::string_view tone_curve_name(ToneCurve curve) {
    switch (curve) {
    case ToneCurve::none: return "none";
    case ToneCurve::khr_neutral: return "khr-neutral";
    case ToneCurve::aces: return "aces";
    }
    return "?";
}

std::optional<ToneCurve> parse_tone_curve(std::string_view name) {
    for (ToneCurve c : {ToneCurve::none, ToneCurve::khr_neutral, ToneCurve::aces})
        if (tone_curve_name(c) == name) return c;
    return std::nullopt;
}

glm::vec3 display_linear(glm::vec3 radiance, const Display& display) {
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) c[i] = std::isnan(radiance[i]) ? 0.0f : std::max(radiance[i], 0.0f);
    c *= std::exp2(display.exposure);
    switch (display.curve) {
    case ToneCurve::none: return c;
    case ToneCurve::khr_neutral: return khr_neutral(c);
    case ToneCurve::aces: return aces(c);
    }
    return c;
}

double clipped_fraction(const std::vector<float>& rgba, const Display& display) {
    const std::size_t pixels = rgba.size() / 4;
    if (pixels == 0) return 0.0;
    std::size_t clipped = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        const glm::vec3 c = display_linear({rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]}, display);
        if (srgb_encode(std::max({c.r, c.g, c.b})) * 255.0f >= 254.5f) ++clipped;
    }
    return static_cast<double>(clipped) / static_cast<double>(pixels);
}

}  // namespace xilight::image
