#include "render/options.hpp"

#include "lighting/hemisphere.hpp"
#include "lighting/light_samples.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace xilight::render {
namespace {

using S = RenderSettings;

bool always(const S&) { return true; }
bool with_probes(const S& s) { return s.indirect == Indirect::probes; }

template <typename T>
std::optional<double> value_of(const std::optional<T>& v) {
    return v ? std::optional<double>(double(*v)) : std::nullopt;
}

constexpr double largest = std::numeric_limits<double>::max();  // finite: infinity is refused

// Help texts as `xilight render --help` prints them.
const std::array<RenderOption, 12> options{{
    {Setting::samples, "samples", OptionValues::whole, 1, double(lighting::max_hemisphere_samples), "from 1 to 4096",
     "N, points on the hemisphere per shadowed pixel (seed), 1-4096",
     [](const S& s) -> std::optional<double> { return s.samples; },
     [](S& s, double v) { s.samples = std::uint32_t(v); }, always},
    {Setting::radius, "radius", OptionValues::number, 0, largest, ">= 0",
     "r, radius of the hemisphere in scene units (seed); default: 5% of the scene's largest extent",
     [](const S& s) { return value_of(s.radius); }, [](S& s, double v) { s.radius = float(v); }, always},
    {Setting::shadow_map, "shadow-map", OptionValues::whole, 1, 4294967295.0, "from 1 to 4294967295",
     "Texels per side of each shadow map (512, 1024, 2048, ...); clamped to the device limit. A light that casts "
     "shadows beyond one map's 80 degrees gets a cube of maps, each face half this size",
     [](const S& s) -> std::optional<double> { return s.shadow_map; },
     [](S& s, double v) { s.shadow_map = std::uint32_t(v); }, always},
    {Setting::light_samples, "light-samples", OptionValues::whole, 1, double(lighting::max_light_samples),
     "from 1 to 64",
     "Points over each area light that shadow maps look from (soft), 1-64; each map is --shadow-map divided by "
     "ceil(sqrt of this) across",
     [](const S& s) -> std::optional<double> { return s.light_samples; },
     [](S& s, double v) { s.light_samples = std::uint32_t(v); }, always},
    {Setting::pcf_size, "pcf-size", OptionValues::odd_whole, 1, 15, "from 1 to 15",
     "Texels across pcf's block, odd, 1-15",
     [](const S& s) -> std::optional<double> { return s.pcf_size; },
     [](S& s, double v) { s.pcf_size = std::uint32_t(v); }, always},
    {Setting::msaa, "msaa", OptionValues::sample_count, 1, 8, "1, 2, 4 or 8",
     "Samples per pixel (multisample anti-aliasing): 1, 2, 4 or 8, as the device supports; the resolve averages "
     "linear radiance. 1: none",
     [](const S& s) -> std::optional<double> { return s.msaa; },
     [](S& s, double v) { s.msaa = std::uint32_t(v); }, always},
    {Setting::probes, "probes", OptionValues::whole, 8, 32768, "from 8 to 32768",
     "Probes in the grid, about (default 512), 8-32768",
     [](const S& s) { return value_of(s.probes.budget); },
     [](S& s, double v) { s.probes.budget = std::uint32_t(v); }, with_probes},
    {Setting::probe_spacing, "probe-spacing", OptionValues::number, 1e-30, largest, "> 0",
     "Distance between probes in scene units, instead of --probes",
     [](const S& s) { return value_of(s.probes.spacing); },
     [](S& s, double v) { s.probes.spacing = float(v); }, with_probes},
    {Setting::probe_rays, "probe-rays", OptionValues::whole, 16, 1024, "from 16 to 1024",
     "Fixed ray directions per probe, 16-1024",
     [](const S& s) -> std::optional<double> { return s.probes.rays; },
     [](S& s, double v) { s.probes.rays = std::uint32_t(v); }, with_probes},
    {Setting::gi_tolerance, "gi-tolerance", OptionValues::number, 1e-6, 0.5, "from 1e-6 to 0.5",
     "Converged when the error the updates leave (estimated from how their changes shrink) is at most this "
     "fraction of every probe texel (docs/method.md)",
     [](const S& s) -> std::optional<double> { return s.probes.tolerance; },
     [](S& s, double v) { s.probes.tolerance = float(v); }, with_probes},
    {Setting::gi_updates, "gi-updates", OptionValues::whole, 1, 256, "from 1 to 256",
     "Most probe updates (bounces) a still frame runs; default: from the scene's reflectances",
     [](const S& s) { return value_of(s.probes.max_updates); },
     [](S& s, double v) { s.probes.max_updates = std::uint32_t(v); }, with_probes},
    {Setting::light_radius, "light-radius", OptionValues::number, 0, 1e18, "from 0 to 1e18",
     "Radius of every point and spot light, in scene units: soft casts the penumbrae of a ball this large "
     "(default: the file's KHR_lights_punctual extras.radius, else 0)",
     [](const S& s) { return value_of(s.light_radius); },
     [](S& s, double v) { s.light_radius = float(v); }, always},
}};

}  // namespace

std::optional<std::string> RenderOption::problem(double value) const {
    const bool whole = values != OptionValues::number;
    const std::string expected = values == OptionValues::odd_whole ? "expected an odd whole number "
                                 : whole                            ? "expected a whole number "
                                                                    : "expected a number ";
    if (values == OptionValues::sample_count) {
        if (value == 1 || value == 2 || value == 4 || value == 8) return std::nullopt;
        return "expected " + std::string(range);
    }
    // NaN fails every comparison, so it is refused here too.
    const bool in_range = value >= min && value <= max && (!whole || value == std::floor(value));
    const bool odd = values != OptionValues::odd_whole || std::fmod(value, 2.0) == 1.0;
    if (in_range && odd) return std::nullopt;
    return expected + std::string(range);
}

std::string RenderOption::described() const {
    return values == OptionValues::odd_whole ? "odd, " + std::string(range) : std::string(range);
}

std::string RenderOption::spelled(double value) const {
    char text[32];
    if (values != OptionValues::number) {
        std::snprintf(text, sizeof text, "%.0f", value);
        return text;
    }
    return exact_text(float(value));  // the settings hold floats
}

std::string exact_text(float value) {
    char text[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, double(value));
        if (std::strtof(text, nullptr) == value) break;
    }
    return text;
}

std::span<const RenderOption> render_options() { return options; }

const RenderOption& render_option(Setting setting) {
    for (const RenderOption& o : options)
        if (o.setting == setting) return o;
    throw std::logic_error("render_option: a setting without a row");
}

}  // namespace xilight::render
