// What a person sees: radiance scaled by an exposure and shaped by a tone
// curve before 8-bit formats (PNG, JPEG) encode it to sRGB. Float formats
// (EXR, TIFF, HDR) stay linear radiance, untouched.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string_view>
#include <vector>

namespace xilight::image {

enum class ToneCurve {
    none,         // clip at 1: radiance in physical units stays comparable (the Cornell box)
    khr_neutral,  // Khronos PBR Neutral: base colours kept up to 0.76, highlights compressed to 1
    aces,         // ACES filmic, Narkowicz's 2015 fit: contrast and a shoulder, colours shifted
};

inline constexpr const char* tone_curve_names = "none, khr-neutral, aces";
std::string_view tone_curve_name(ToneCurve curve);
std::optional<ToneCurve> parse_tone_curve(std::string_view name);

struct Display {
    float exposure = 0.0f;  // EV: radiance times 2^exposure
    ToneCurve curve = ToneCurve::none;
    friend bool operator==(const Display&, const Display&) = default;
};

// Linear display values of one radiance: exposed, then the curve. `none`
// leaves values above 1, which encoding clips; the curves stay within [0, 1].
// Negative and NaN radiance count as 0.
glm::vec3 display_linear(glm::vec3 radiance, const Display& display);

// The share of pixels of `rgba` (4 floats each) with a channel that the
// display clips: one that 8-bit sRGB encodes as 255.
double clipped_fraction(const std::vector<float>& rgba, const Display& display);

}  // namespace xilight::image
