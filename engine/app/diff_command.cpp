#include "app/diff_command.hpp"

#include "app/exit_codes.hpp"
#include "app/failure.hpp"
#include "app/option_checks.hpp"
#include "app/path_checks.hpp"
#include "image/atomic_file.hpp"
#include "image/image_io.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace xilight::app {
namespace {

using image::DiffResult;
using image::DiffVerdict;

int exit_code(DiffVerdict verdict) {
    switch (verdict) {
        case DiffVerdict::pass: return diff_pass;
        case DiffVerdict::warning: return diff_warning;
        case DiffVerdict::fail: return diff_fail;
        case DiffVerdict::mismatch: return diff_mismatch;
        case DiffVerdict::unreadable: return diff_file_error;
    }
    return diff_file_error;
}

double percent_of(std::uint64_t count, std::uint64_t total) {
    return total == 0 ? 0.0 : 100.0 * static_cast<double>(count) / static_cast<double>(total);
}

std::string upper(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

void print_summary(const DiffResult& r) {
    const image::DiffMetrics& m = r.metrics;
    std::printf("%s: mean %.6g, RMS %.6g, PSNR %.2f dB, max %.6g at (%d, %d) %s, %llu of %llu pixels (%.4g%%) "
                "over --fail %g",
                upper(image::verdict_name(r.verdict)).c_str(), m.mean_error, m.rms_error, m.psnr, m.max_error,
                m.max_x, m.max_y, m.max_channel.c_str(), static_cast<unsigned long long>(m.failing_pixels),
                static_cast<unsigned long long>(m.pixels), percent_of(m.failing_pixels, m.pixels), r.tolerances.fail);
    if (m.nonfinite_pixels > 0) {
        std::printf(", %llu with NaN or infinite differences", static_cast<unsigned long long>(m.nonfinite_pixels));
    }
    std::printf("\n");
}

nlohmann::ordered_json image_json(const image::DiffImageInfo& info) {
    nlohmann::ordered_json j = {{"file", info.file.string()}};
    const bool read = !info.channels.empty();
    j["width"] = read ? nlohmann::ordered_json(info.width) : nullptr;
    j["height"] = read ? nlohmann::ordered_json(info.height) : nullptr;
    j["channels"] = info.channels;
    return j;
}

// Infinite values (PSNR of identical images, unset limits) are written as null.
std::string result_json(const DiffResult& r) {
    const image::DiffTolerances& t = r.tolerances;
    const image::DiffMetrics& m = r.metrics;
    nlohmann::ordered_json j;
    j["verdict"] = image::verdict_name(r.verdict);
    j["message"] = r.message;
    j["golden"] = image_json(r.golden);
    j["actual"] = image_json(r.actual);
    j["compared_channels"] = r.compared_channels;
    j["alpha_compared"] = r.alpha_compared;
    j["tolerances"] = {{"fail", t.fail},
                       {"warn", t.warn},
                       {"failpercent", t.fail_percent},
                       {"warnpercent", t.warn_percent},
                       {"hardfail", t.hard_fail},
                       {"allowfailures", t.allow_failures},
                       {"psnr_min", t.psnr_min}};
    j["metrics"] = nullptr;
    j["worst_pixel"] = nullptr;
    if (r.compared()) {
        j["metrics"] = {{"mean_error", m.mean_error},
                        {"rms_error", m.rms_error},
                        {"psnr", m.psnr},
                        {"max_error", m.max_error},
                        {"pixels", m.pixels},
                        {"failing_pixels", m.failing_pixels},
                        {"failing_percent", percent_of(m.failing_pixels, m.pixels)},
                        {"warning_pixels", m.warning_pixels},
                        {"warning_percent", percent_of(m.warning_pixels, m.pixels)},
                        {"nonfinite_pixels", m.nonfinite_pixels}};
        j["worst_pixel"] = {{"x", m.max_x},
                            {"y", m.max_y},
                            {"channel", m.max_channel},
                            {"golden", m.golden_at_max},
                            {"actual", m.actual_at_max}};
    }
    j["notes"] = r.notes;
    return j.dump(2) + "\n";
}

}  // namespace

CLI::App* add_diff_command(CLI::App& app, DiffOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "diff",
        "Compare an image with a golden one (PNG, EXR or any format OpenImageIO reads), like OpenImageIO's idiff. "
        "The first three colour channels are compared, plus alpha when both images have it. Values are compared "
        "as OpenImageIO reads them: 8-bit files as stored code values in [0, 1] (sRGB PNGs are not linearised), "
        "float files as they are. A pixel is over a threshold when any compared channel's absolute difference is "
        "greater than it.");
    cmd->add_option("golden", o.golden, "The reference image")->required();
    cmd->add_option("actual", o.actual, "The image to check")->required();
    const double inf = std::numeric_limits<double>::infinity();
    cmd->add_option("--fail", o.tolerances.fail,
                    "A: pixels over A are failing pixels; any one fails the comparison unless --failpercent or "
                    "--allowfailures excuses it (default 1e-06: any difference fails)")
        ->check(number_in(0.0, inf, ">= 0"));
    cmd->add_option("--failpercent", o.tolerances.fail_percent,
                    "P: failing pixels up to P percent of the image give a warning, not a failure (default 0)")
        ->check(number_in(0.0, 100.0, "from 0 to 100"));
    cmd->add_option("--hardfail", o.tolerances.hard_fail,
                    "H: any value differing by more than H fails, whatever --failpercent and --allowfailures say "
                    "(default: none)")
        ->check(number_in(0.0, inf, ">= 0"));
    cmd->add_option("--allowfailures", o.tolerances.allow_failures,
                    "N: up to N failing pixels pass, with no warning (default 0)")
        ->check(whole_number_in(0.0, 1e15, ">= 0"));
    cmd->add_option("--warn", o.warn,
                    "W: pixels over W are warning pixels (default: the --fail value; a W above --fail acts as "
                    "--fail)")
        ->check(number_in(0.0, inf, ">= 0"));
    cmd->add_option("--warnpercent", o.tolerances.warn_percent,
                    "P: warning pixels up to P percent of the image give no warning (default 0)")
        ->check(number_in(0.0, 100.0, "from 0 to 100"));
    cmd->add_option("--psnr-min", o.tolerances.psnr_min,
                    "DB: fail when the PSNR, 20 log10(peak / RMS error), is below DB; the peak is 1, or the "
                    "largest value in either image if larger (default: none)")
        ->check(number_in(-inf, inf, "(not NaN)"));
    CLI::Option* difference =
        cmd->add_option("-o,--output", o.difference,
                        "Write the colour channels' difference, golden - actual, as .exr (float) or .png (8-bit, "
                        "clamped to [0, 1]; use --abs)");
    cmd->add_flag("--abs", o.absolute, "With -o: write the absolute difference")->needs(difference);
    cmd->add_option("--scale", o.scale, "With -o: multiply the difference by S (default 1)")
        ->check(number_in(std::numeric_limits<double>::min(), inf, "> 0"))
        ->needs(difference);
    cmd->add_option("--heatmap", o.heatmap,
                    "Write a .png of each pixel's largest channel difference through the inferno colour map, "
                    "black at 0 to yellow-white at the larger of --fail and the max error");
    cmd->add_option("--json", o.json,
                    "Write the verdict, metrics, worst pixel, tolerances and both images' names and sizes as JSON");
    cmd->footer(
        "The output files are written for a failure too, atomically.\n"
        "Exit codes: 0 pass; 1 warning (failing pixels excused by --failpercent, or more warning pixels than "
        "--warnpercent allows); 2 fail; 3 the sizes or colour channel counts differ (an alpha channel only one "
        "image has is ignored, with a note); 4 an input cannot be read or an output cannot be written; 64 bad "
        "command line. See docs/diff.md.");
    return cmd;
}

int run_diff(const DiffOptions& o) {
    try {
        if (!o.difference.empty()) image::format_for(o.difference);
        if (!o.heatmap.empty() && image::format_for(o.heatmap) != image::Format::png) {
            return fail(exit_usage, o.heatmap.string() + ": --heatmap writes a .png");
        }
    } catch (const image::ImageError& e) {
        return fail(exit_usage, e.what());
    }
    // An output over an image being compared, or over another output, would
    // destroy it (GOLDEN and ACTUAL may be one file); a missing folder would
    // fail after the first output was written.
    for (const NamedPath& input : {NamedPath{"GOLDEN", o.golden}, NamedPath{"ACTUAL", o.actual}}) {
        if (const auto error =
                same_file_twice({input, {"-o", o.difference}, {"--heatmap", o.heatmap}, {"--json", o.json}})) {
            return fail(exit_usage, *error);
        }
    }
    for (const std::filesystem::path& output : {o.difference, o.heatmap, o.json}) {
        if (output.empty()) continue;
        if (const auto error = image::unwritable_target(output)) return fail(diff_file_error, *error);
    }
    image::DiffTolerances tolerances = o.tolerances;
    tolerances.warn = o.warn.value_or(tolerances.fail);

    const DiffResult result = image::compare_images(o.golden, o.actual, tolerances);
    if (result.compared()) {
        print_summary(result);
        std::fflush(stdout);  // the summary first, then any notes
    } else {
        std::fprintf(stderr, "xilight: %s\n", one_line(result.message).c_str());
    }
    for (const std::string& note : result.notes) std::fprintf(stderr, "xilight: note: %s\n", note.c_str());
    try {
        if (result.compared() && !o.difference.empty()) {
            image::write_difference_image(o.difference, result, o.absolute, o.scale);
        }
        if (result.compared() && !o.heatmap.empty()) image::write_heatmap(o.heatmap, result);
        if (!o.json.empty()) image::write_text_file(o.json, result_json(result));
    } catch (const image::ImageError& e) {
        return fail(diff_file_error, e.what());
    }
    return exit_code(result.verdict);
}

}  // namespace xilight::app
