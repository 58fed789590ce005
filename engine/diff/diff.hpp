// Comparing two images for CI, from any renderer: OpenImageIO's
// ImageBufAlgo::compare metrics, a pass/warning/fail verdict under
// idiff-style tolerances, and the difference and heatmap images.
//
// Values are compared as OpenImageIO reads them into floats: 8-bit files in
// [0, 1] as stored (sRGB-encoded, not linearised), float files as they are.
#pragma once

#include "image/image_format.hpp"

#include <cstdint>
#include <optional>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace xilight::diff {

// A value is "over" a threshold when |golden - actual| > threshold (strictly),
// and a pixel is over it when any compared channel is. The defaults are
// idiff's: any difference above 1e-6 fails.
struct DiffTolerances {
    double fail = 1e-6;          // pixels over this are failing pixels
    double warn = 1e-6;          // pixels over this are warning pixels; a value above `fail` acts as `fail`
    double fail_percent = 0.0;   // failing pixels up to this percentage make a warning, not a failure
    double warn_percent = 0.0;   // warning pixels up to this percentage are no warning
    double hard_fail = std::numeric_limits<double>::infinity();  // any value over this fails
    double hard_warn = std::numeric_limits<double>::infinity();  // any value over this warns
    std::uint64_t allow_failures = 0;  // up to this many failing pixels pass
    double psnr_min = -std::numeric_limits<double>::infinity();  // a lower PSNR fails
    // idiff -p: also run Hector Yee's perceptual metric (ImageBufAlgo::compare_Yee);
    // more perceptually different pixels than fail_percent allows fail.
    bool perceptual = false;
};

enum class DiffVerdict { pass, warning, fail, mismatch, unreadable };
std::string_view verdict_name(DiffVerdict verdict);  // "pass", "warning", ...

// What ImageBufAlgo::compare measured on the compared channels, plus the
// pixels it cannot measure: those where a NaN or infinity differs.
struct DiffMetrics {
    double mean_error = 0.0;  // mean |difference| over all compared values (finite ones)
    double rms_error = 0.0;
    // 20 log10(peak / RMS), the peak being 1 or, if larger, the largest value
    // in either image (OIIO's definition, for HDR images); infinite if equal.
    double psnr = std::numeric_limits<double>::infinity();
    double max_error = 0.0;   // infinite where a non-finite value differs
    int max_x = 0, max_y = 0;
    std::string max_channel;  // the golden image's name for it
    std::vector<float> golden_at_max, actual_at_max;  // the compared channels at (max_x, max_y)
    std::uint64_t pixels = 0;
    std::uint64_t failing_pixels = 0;  // over the failure threshold (finite differences)
    std::uint64_t warning_pixels = 0;  // over the effective warning threshold, failing ones included
    std::uint64_t nonfinite_pixels = 0;  // a NaN or infinity in one image and not the same in the other
    std::uint64_t perceptual_failures = 0;  // with DiffTolerances::perceptual
};

// One image of a file: a subimage (an EXR part, a TIFF page) at one MIP level.
struct ImagePart {
    int subimage = 0;
    int miplevel = 0;
    bool operator==(const ImagePart&) const = default;
};

// Every subimage and MIP level of a file, in order; empty when it cannot be read.
std::vector<ImagePart> parts_of(const std::filesystem::path& file);

struct DiffImageInfo {
    std::filesystem::path file;
    int width = 0, height = 0;
    std::vector<std::string> channels;  // every channel's name in the file
    bool linear = false;                // stored as floats (EXR, HDR): linear values, not sRGB codes
};

struct DiffResult {
    DiffVerdict verdict = DiffVerdict::unreadable;
    std::string message;  // why, for mismatch and unreadable
    ImagePart part;       // which image of both files was compared
    DiffImageInfo golden, actual;
    DiffTolerances tolerances;                // as applied (warn is the effective one)
    std::vector<std::string> compared_channels;  // the golden image's names; alpha last when compared
    bool alpha_compared = false;
    std::vector<std::string> notes;           // e.g. an alpha channel only one image has
    DiffMetrics metrics;                      // valid when compared()
    std::vector<float> difference;            // golden - actual, row-major, compared channels interleaved
    std::vector<float> golden_values, actual_values;  // the compared channels, as `difference`

    bool compared() const { return verdict != DiffVerdict::mismatch && verdict != DiffVerdict::unreadable; }
};

// Reads both files and compares their first three colour channels, plus
// alpha when both have one (one image's alpha alone is ignored, with a note).
// Different sizes or colour channel counts give `mismatch`; a file that
// cannot be read gives `unreadable`. Never throws for a bad input file.
DiffResult compare_images(const std::filesystem::path& golden, const std::filesystem::path& actual,
                          const DiffTolerances& tolerances, ImagePart part = {});

// The verdict of measured metrics under the tolerances (the rules of docs/diff.md).
DiffVerdict judge(const DiffMetrics& metrics, const DiffTolerances& tolerances);

// The colour channels of the difference, times `scale`, optionally absolute,
// as float (EXR, TIFF, HDR) or 8-bit (PNG, JPEG: clamped to [0, 1]), in
// `format` or the file's; written atomically. Throws ImageError. `result`
// must be compared().
void write_difference_image(const std::filesystem::path& file, const DiffResult& result, bool absolute, float scale,
                            std::optional<image::Format> format = std::nullopt);

// Each pixel's largest absolute channel difference, from 0 up to
// heatmap_range(), through the "inferno" colour map (black: no difference)
// as an 8-bit RGB PNG; written atomically. Throws ImageError. `result` must
// be compared().
void write_heatmap(const std::filesystem::path& file, const DiffResult& result);

// The difference the heat map's brightest colour stands for: the larger of
// the failure threshold and the largest finite difference.
double heatmap_range(const DiffResult& result);

}  // namespace xilight::diff
