// The render settings a user sets by number, one row each: the one list that
// the command line's options, the renderer's checks, the command line the
// viewer writes, the viewer's panel and --stats read. A row says what the
// setting is called (`--NAME` on the command line, NAME with underscores in
// --stats), which values it takes, what it is for and when the frame reads
// it. Settings that are not one number (the technique, the size, the sky,
// points) are RenderSettings fields of their own.
#pragma once

#include "render/settings.hpp"

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace xilight::render {

enum class Setting {
    samples, radius, shadow_map, light_samples, pcf_size, msaa,
    probes, probe_spacing, probe_rays, gi_tolerance, gi_updates, light_radius,
};

enum class OptionValues {
    whole,      // a whole number in [min, max]
    odd_whole,  // an odd whole number in [min, max]
    sample_count,  // 1, 2, 4 or 8
    number,     // any number in [min, max]
};

struct RenderOption {
    Setting setting;
    std::string_view name;  // --NAME
    OptionValues values;
    double min, max;
    std::string_view range;  // the values in words: "from 1 to 4096", "> 0" (odd ones: "odd, " before)
    std::string_view help;
    // The value, or none where it is unset and the renderer derives it from the scene.
    std::optional<double> (*get)(const RenderSettings&);
    void (*set)(RenderSettings&, double);
    // Whether the frame these settings describe reads it (the viewer's command line names only those).
    bool (*used)(const RenderSettings&);

    // What is wrong with `value` ("expected a whole number from 1 to 4096"), or none.
    std::optional<std::string> problem(double value) const;
    // The values in words, as help shows them: "odd, from 1 to 15".
    std::string described() const;
    // The value as the command line spells it (whole numbers without a point, others exactly).
    std::string spelled(double value) const;
};

// A setting the renderer refuses, in the renderer's terms: `setting` is its
// name (a row's, or "size", "sky", "ambient"), what() "NAME: problem". The
// command line reports it as its option, --NAME.
class SettingError : public std::invalid_argument {
public:
    SettingError(std::string_view setting, const std::string& problem)
        : std::invalid_argument(std::string(setting) + ": " + problem), setting_(setting) {}
    const std::string& setting() const { return setting_; }

private:
    std::string setting_;
};

// `value` with as few digits as read back as the same float (at most 9).
std::string exact_text(float value);

// Every row, in the order the command line's help lists them.
std::span<const RenderOption> render_options();
const RenderOption& render_option(Setting setting);

}  // namespace xilight::render
