#include "app/diff_command.hpp"

#include "app/console.hpp"
#include "app/diff_json.hpp"
#include "app/exit_codes.hpp"
#include "app/failure.hpp"
#include "app/option_checks.hpp"
#include "app/path_checks.hpp"
#include "diff/diff_report.hpp"
#include "image/image_io.hpp"
#include "image/output_target.hpp"

#include <cctype>
#include <cstdio>
#include <limits>
#include <string>

namespace xilight::app {
namespace {

using diff::DiffResult;
using diff::DiffVerdict;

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

std::string values(const std::vector<float>& v) {
    std::string text;
    for (const float x : v) text += (text.empty() ? "" : ", ") + std::to_string(x);
    return text;
}

// The one-line verdict; `part` names the subimage when -a compares several.
void print_summary(std::FILE* out, const DiffResult& r, const std::string& part) {
    const diff::DiffMetrics& m = r.metrics;
    std::fprintf(out, "%s%s: mean %.6g, RMS %.6g, PSNR %.2f dB, max %.6g at (%d, %d) %s, %llu of %llu pixels (%.4g%%) "
                      "over --fail %g",
                 part.c_str(), upper(diff::verdict_name(r.verdict)).c_str(), m.mean_error, m.rms_error, m.psnr,
                 m.max_error, m.max_x, m.max_y, one_line(m.max_channel).c_str(),
                 static_cast<unsigned long long>(m.failing_pixels), static_cast<unsigned long long>(m.pixels), percent_of(m.failing_pixels, m.pixels), r.tolerances.fail);
    if (m.nonfinite_pixels > 0) {
        std::fprintf(out, ", %llu with NaN or infinite differences", static_cast<unsigned long long>(m.nonfinite_pixels));
    }
    std::fprintf(out, "\n");
}

// -v: what idiff -v prints, one fact a line.
void print_details(std::FILE* out, const DiffResult& r) {
    const diff::DiffMetrics& m = r.metrics;
    const diff::DiffTolerances& t = r.tolerances;
    std::fprintf(out, "  %d x %d, compared channels:", r.golden.width, r.golden.height);
    for (const std::string& c : r.compared_channels) std::fprintf(out, " %s", one_line(c).c_str());  // names from the files
    std::fprintf(out, "\n  mean error = %.6g\n  RMS error = %.6g\n  peak SNR = %.6g dB\n", m.mean_error, m.rms_error,
                 m.psnr);
    std::fprintf(out, "  max error = %.6g at (%d, %d) %s: golden %s, actual %s\n", m.max_error, m.max_x, m.max_y,
                 one_line(m.max_channel).c_str(), values(m.golden_at_max).c_str(), values(m.actual_at_max).c_str());
    std::fprintf(out, "  %llu pixels (%.4g%%) over --fail %g\n  %llu pixels (%.4g%%) over --warn %g\n",
                 static_cast<unsigned long long>(m.failing_pixels), percent_of(m.failing_pixels, m.pixels), t.fail,
                 static_cast<unsigned long long>(m.warning_pixels), percent_of(m.warning_pixels, m.pixels), t.warn);
    if (t.perceptual) {
        std::fprintf(out, "  %llu pixels (%.4g%%) failed the perceptual test\n",
                     static_cast<unsigned long long>(m.perceptual_failures), percent_of(m.perceptual_failures, m.pixels));
    }
}

// What -a compares: every part of both files, or the first.
std::vector<diff::ImagePart> parts_to_compare(const DiffOptions& o, std::string& mismatch) {
    if (!o.all_parts) {
        const auto golden = diff::parts_of(o.golden), actual = diff::parts_of(o.actual);
        const auto subimages = [](const std::vector<diff::ImagePart>& parts) {
            return parts.empty() ? 0 : parts.back().subimage + 1;
        };
        if (subimages(golden) > 1 || subimages(actual) > 1) {
            note("only the first subimage was compared (of " + std::to_string(subimages(golden)) + " and " +
                 std::to_string(subimages(actual)) + "); -a compares them all");
        }
        return {{}};
    }
    const auto golden = diff::parts_of(o.golden), actual = diff::parts_of(o.actual);
    if (!golden.empty() && !actual.empty() && golden != actual) {
        mismatch = "the images have different subimages or MIP levels: golden " + o.golden.string() + " has " +
                   std::to_string(golden.size()) + ", actual " + o.actual.string() + " has " +
                   std::to_string(actual.size());
    }
    return golden.empty() || actual.empty() ? std::vector<diff::ImagePart>{{}} : golden;
}

bool to_standard_output(const std::filesystem::path& path) {
    return !path.empty() && image::resolve_output(path).descriptor == 1;
}

}  // namespace

CLI::App* add_diff_command(CLI::App& app, DiffOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "diff",
        "Compare an image with a golden one (PNG, EXR or any format OpenImageIO reads), like OpenImageIO's idiff, "
        "whose spellings (-fail 0.004, -abs, -od) it accepts too. "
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
    cmd->add_option("--hardwarn", o.tolerances.hard_warn,
                    "H: any value differing by more than H gives at least a warning (default: none)")
        ->check(number_in(0.0, inf, ">= 0"));
    cmd->add_option("--psnr-min", o.tolerances.psnr_min,
                    "DB: fail when the PSNR, 20 log10(peak / RMS error), is below DB; the peak is 1, or the "
                    "largest value in either image if larger (default: none)")
        ->check(number_in(-inf, inf, "(not NaN)"));
    cmd->add_flag("-p,--perceptual", o.tolerances.perceptual,
                  "Also run Hector Yee's perceptual metric (as idiff -p); more perceptually different pixels than "
                  "--failpercent allows fail");
    cmd->add_flag("-a,--all", o.all_parts, "Compare every subimage and MIP level, not only the first");
    CLI::Option* difference =
        cmd->add_option("-o,--output", o.difference,
                        "Write the colour channels' difference, golden - actual: .exr, .tif, .hdr (float) or .png, "
                        ".jpg (8-bit, clamped to [0, 1]; use --abs); - for standard output");
    cmd->add_flag("--abs", o.absolute, "With -o: write the absolute difference")->needs(difference);
    cmd->add_option("--scale", o.scale, "With -o: multiply the difference by S (default 1)")
        ->check(number_in(std::numeric_limits<double>::min(), inf, "> 0"))
        ->needs(difference);
    cmd->add_flag("--od", o.only_if_different, "With -o: write it only when some value differs")->needs(difference);
    cmd->add_option("--format", o.format,
                    "With -o: the image format (" + std::string(image::format_names) + "); default: the extension")
        ->needs(difference);
    cmd->add_option("--heatmap", o.heatmap,
                    "Write a .png of each pixel's largest channel difference through the inferno colour map, "
                    "black at 0 to yellow-white at the larger of --fail and the max error");
    cmd->add_option("--json", o.json,
                    "Write the verdict, metrics, worst pixel, tolerances and both images' names and sizes as JSON; - "
                    "for standard output (the verdict line then goes to standard error)");
    cmd->add_option("--html", o.html,
                    "Write DIR/report.html, one self-contained page: verdict, metrics, the golden, actual and heat "
                    "map images with its colour scale");
    cmd->footer(
        "The output files are written for a failure too, atomically, through symbolic links; - is standard output.\n"
        "Exit codes: 0 pass; 1 warning (failing pixels excused by --failpercent, more warning pixels than "
        "--warnpercent allows, or a value over --hardwarn); 2 fail; 3 the sizes or colour channel counts differ (an "
        "alpha channel only one image has is ignored, with a note); 4 an input cannot be read or an output cannot "
        "be written; 64 bad command line. See docs/diff.md.");
    return cmd;
}

int run_diff(const DiffOptions& o) {
    std::optional<image::Format> format;
    if (!o.format.empty() && !(format = image::parse_format(o.format))) {
        return fail(exit_usage, "--format: expected " + std::string(image::format_names) + ", got '" + o.format + "'");
    }
    try {
        if (!o.difference.empty()) image::format_for(o.difference, format);
        if (!o.heatmap.empty() && image::format_for(o.heatmap) != image::Format::png) {
            return fail(exit_usage, o.heatmap.string() + ": --heatmap writes a .png");
        }
    } catch (const image::ImageError& e) {
        return fail(exit_usage, e.what());
    }
    // An output over an image being compared, or over another output, would
    // destroy it (GOLDEN and ACTUAL may be one file); a missing folder would
    // fail after the first output was written.
    const std::filesystem::path report = o.html.empty() ? o.html : o.html / "report.html";
    for (const NamedPath& input : {NamedPath{"GOLDEN", o.golden}, NamedPath{"ACTUAL", o.actual}}) {
        if (const auto error = same_file_twice(
                {input, {"-o", o.difference}, {"--heatmap", o.heatmap}, {"--json", o.json}, {"--html", report}})) {
            return fail(exit_usage, *error);
        }
    }
    for (const std::filesystem::path& output : {o.difference, o.heatmap, o.json}) {
        if (output.empty()) continue;
        if (const auto error = image::unwritable_target(output)) return fail(diff_file_error, *error);
    }
    std::error_code ec;
    if (!o.html.empty() && std::filesystem::exists(o.html, ec) && !std::filesystem::is_directory(o.html, ec)) {
        return fail(diff_file_error, o.html.string() + ": --html names a folder, and this is not one");
    }
    diff::DiffTolerances tolerances = o.tolerances;
    tolerances.warn = o.warn.value_or(tolerances.fail);

    // With any output on standard output, the verdict goes to stderr, so
    // that standard output holds that output alone.
    const bool data_on_stdout =
        to_standard_output(o.difference) || to_standard_output(o.heatmap) || to_standard_output(o.json);
    std::FILE* verdicts = data_on_stdout ? stderr : stdout;
    std::string mismatch;
    const std::vector<diff::ImagePart> parts = parts_to_compare(o, mismatch);
    DiffResult shown;  // the worst comparison: the one the files show
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const DiffResult result = diff::compare_images(o.golden, o.actual, tolerances, parts[i]);
        const std::string part = parts.size() > 1 ? "subimage " + std::to_string(parts[i].subimage) + ", MIP level " +
                                                        std::to_string(parts[i].miplevel) + ": "
                                                  : "";
        if (!result.compared()) {
            fail(exit_code(result.verdict), result.message);
        } else if (verbosity() != Verbosity::quiet) {
            print_summary(verdicts, result, part);
            if (verbosity() == Verbosity::verbose) print_details(verdicts, result);
        } else if (result.verdict == DiffVerdict::fail) {
            print_summary(stderr, result, part);  // idiff -q says FAILURE, and only that
        }
        std::fflush(verdicts);  // the summary first, then any notes
        for (const std::string& n : result.notes) note(n);
        if (i == 0 || exit_code(result.verdict) > exit_code(shown.verdict)) shown = result;
        if (!result.compared()) break;
    }
    if (!mismatch.empty() && shown.compared()) {
        fail(diff_fail, mismatch);
        shown.verdict = DiffVerdict::fail;
        shown.message = mismatch;
    }
    try {
        const bool differs = shown.compared() && shown.metrics.max_error > 0.0;
        if (shown.compared() && !o.difference.empty() && (differs || !o.only_if_different)) {
            diff::write_difference_image(o.difference, shown, o.absolute, o.scale, format);
        }
        if (shown.compared() && !o.heatmap.empty()) diff::write_heatmap(o.heatmap, shown);
        if (!o.json.empty()) image::write_text_file(o.json, result_json(shown));
        if (!o.html.empty()) diff::write_diff_report(o.html, shown);
    } catch (const image::ImageError& e) {
        return fail(diff_file_error, e.what());
    }
    return exit_code(shown.verdict);
}

}  // namespace xilight::app
