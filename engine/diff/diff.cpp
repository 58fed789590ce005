#include "diff/diff.hpp"

#include "image/atomic_file.hpp"
#include "image/captured_stderr.hpp"
#include "diff/diff_images.hpp"
#include "image/image_io.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace xilight::diff {

namespace {
using image::AtomicFile;
using image::CapturedStderr;
using image::Format;
using image::ImageError;
using image::describe;
using image::format_for;
using image::is_float;
using image::oiio_name;

std::string size_text(const DiffImageInfo& info) {
    return std::to_string(info.width) + "x" + std::to_string(info.height);
}

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
}

// OpenImageIO's error, which repeats libpng's lines over several, as one
// line: "Read error: hit end of file; PNG read error: IDAT: ...".
std::string one_message(const std::string& error) {
    std::vector<std::string> parts;
    for (std::size_t begin = 0; begin < error.size();) {
        const std::size_t end = std::min(error.find('\n', begin), error.size());
        std::string part = error.substr(begin, end - begin);
        begin = end + 1;
        if (!part.empty() && std::find(parts.begin(), parts.end(), part) == parts.end()) parts.push_back(part);
    }
    std::string message;
    for (const std::string& part : parts) message += (message.empty() ? "" : "; ") + part;
    return message.empty() ? "unknown error" : message;
}

// Reads the whole file as floats; false (with `error` naming the file) when it
// cannot. What the image libraries print meanwhile becomes `notes` when the
// file is read (a libpng warning, say); when it is not, OpenImageIO's error
// says it already.
bool read_image(std::string_view role, const std::filesystem::path& file, ImagePart part, OIIO::ImageBuf& buffer,
                DiffImageInfo& info, std::string& error, std::vector<std::string>& notes) {
    // Values as stored: no premultiplying an unassociated alpha (as OIIO does
    // for PNG by default), so an RGBA file's colours compare with an RGB one's.
    // A FIFO or a device would block the reader or feed it without end.
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        error = "cannot read the " + std::string(role) + " image " + file.string() + ": not a regular file";
        return false;
    }
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    const CapturedStderr library_output;
    buffer.reset(file.string(), part.subimage, part.miplevel, nullptr, &config);
    if (!buffer.read(part.subimage, part.miplevel, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
        error = "cannot read the " + std::string(role) + " image " + file.string() + ": " +
                one_message(buffer.geterror());
        return false;
    }
    for (const std::string& line : library_output.lines()) notes.push_back(file.string() + ": " + line);
    const OIIO::ImageSpec& spec = buffer.spec();
    info.width = spec.width;
    info.height = spec.height;
    info.channels = spec.channelnames;
    info.linear = spec.format.is_floating_point();
    return true;
}

// Up to three channels that are neither alpha nor depth, in file order.
std::vector<int> colour_channels(const OIIO::ImageSpec& spec) {
    std::vector<int> channels;
    for (int c = 0; c < spec.nchannels && channels.size() < 3; ++c) {
        if (c != spec.alpha_channel && c != spec.z_channel) channels.push_back(c);
    }
    return channels;
}

// Equal infinities and two NaNs match; any other NaN or infinity is a
// difference that compare() leaves out of its counts.
bool same_nonfinite(float golden, float actual) {
    return !std::isfinite(golden) && (golden == actual || (std::isnan(golden) && std::isnan(actual)));
}
bool nonfinite_differs(float golden, float actual) {
    return (!std::isfinite(golden) || !std::isfinite(actual)) && !same_nonfinite(golden, actual);
}

// The chosen channels, with the data window moved to (0, 0) so pixels pair up by position.
OIIO::ImageBuf select_channels(const OIIO::ImageBuf& source, const std::vector<int>& order) {
    OIIO::ImageBuf selected = OIIO::ImageBufAlgo::channels(source, static_cast<int>(order.size()), order);
    selected.set_origin(0, 0);
    return selected;
}

// "3 (R, G, B)"
std::string channel_list(const DiffImageInfo& info, const std::vector<int>& channels) {
    std::vector<std::string> names;
    for (int c : channels) names.push_back(info.channels[c]);
    return std::to_string(channels.size()) + " (" + joined(names) + ")";
}

void note_ignored_channels(DiffResult& result, const DiffImageInfo& info, int alpha, const std::vector<int>& compared) {
    std::vector<std::string> ignored;
    for (int c = 0; c < static_cast<int>(info.channels.size()); ++c) {
        if (std::find(compared.begin(), compared.end(), c) != compared.end()) continue;
        ignored.push_back(info.channels[c] + (c == alpha ? " (the other image has no alpha)" : ""));
    }
    if (!ignored.empty()) result.notes.push_back(info.file.string() + ": not compared: " + joined(ignored));
}

// Fills the metrics of two buffers with the same size and channels.
void measure(const OIIO::ImageBuf& golden, const OIIO::ImageBuf& actual, DiffResult& result) {
    const DiffTolerances& t = result.tolerances;
    const OIIO::ImageBufAlgo::CompareResults compared = OIIO::ImageBufAlgo::compare(
        golden, actual, static_cast<float>(t.fail), static_cast<float>(t.warn), 0.0f, 0.0f);
    DiffMetrics& m = result.metrics;
    m.mean_error = compared.meanerror;
    m.rms_error = compared.rms_error;
    m.psnr = compared.PSNR;
    m.max_error = compared.maxerror;
    m.max_x = compared.maxx;
    m.max_y = compared.maxy;
    m.max_channel = result.compared_channels[compared.maxc];
    m.failing_pixels = compared.nfail;
    m.warning_pixels = compared.nwarn;

    const int channels = golden.nchannels();
    const std::size_t pixels = std::size_t(golden.spec().width) * golden.spec().height;
    m.pixels = pixels;
    std::vector<float> golden_values(pixels * channels), actual_values(pixels * channels);
    golden.get_pixels(golden.roi(), OIIO::TypeDesc::FLOAT, golden_values.data());
    actual.get_pixels(actual.roi(), OIIO::TypeDesc::FLOAT, actual_values.data());
    result.difference.resize(pixels * channels);
    result.golden_values = golden_values;
    result.actual_values = actual_values;
    for (std::size_t p = 0; p < pixels; ++p) {
        bool nonfinite = false;
        for (int c = 0; c < channels; ++c) {
            const std::size_t i = p * channels + c;
            const float g = golden_values[i], a = actual_values[i];
            result.difference[i] = same_nonfinite(g, a) ? 0.0f : g - a;  // NaN or infinite where they differ
            if (nonfinite_differs(g, a) && m.nonfinite_pixels == 0 && !nonfinite) {
                // OIIO's compare skips non-finite values; the first one is the worst pixel.
                m.max_error = std::numeric_limits<double>::infinity();
                m.max_x = int(p % std::size_t(golden.spec().width));
                m.max_y = int(p / std::size_t(golden.spec().width));
                m.max_channel = result.compared_channels[std::size_t(c)];
            }
            nonfinite = nonfinite || nonfinite_differs(g, a);
        }
        if (nonfinite) ++m.nonfinite_pixels;
    }
    const std::size_t at_max = (std::size_t(m.max_y) * golden.spec().width + m.max_x) * channels;
    m.golden_at_max.assign(golden_values.begin() + at_max, golden_values.begin() + at_max + channels);
    m.actual_at_max.assign(actual_values.begin() + at_max, actual_values.begin() + at_max + channels);
    if (t.perceptual && golden.nchannels() >= 3) {
        // Yee's metric reads the first three channels as linear RGB, as idiff -p gives them to it.
        OIIO::ImageBufAlgo::CompareResults perceptual;
        m.perceptual_failures = std::uint64_t(std::max(0, OIIO::ImageBufAlgo::compare_Yee(golden, actual, perceptual)));
    }
}

// Writes a float buffer as float (EXR, TIFF, HDR) or 8-bit (PNG, JPEG: OIIO
// clamps and rounds), atomically.
void write_buffer(const std::filesystem::path& file, OIIO::ImageBuf& buffer, std::optional<Format> chosen) {
    const Format format = format_for(file, chosen);
    AtomicFile out_file(file, std::string(extension(format)));
    buffer.set_write_format(is_float(format) ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    if (!buffer.write(out_file.temporary().string(), OIIO::TypeUnknown, oiio_name(format))) {
        throw ImageError(describe(file) + ": writing failed: " + buffer.geterror());
    }
    out_file.commit();
}

}  // namespace

std::string_view verdict_name(DiffVerdict verdict) {
    switch (verdict) {
        case DiffVerdict::pass: return "pass";
        case DiffVerdict::warning: return "warning";
        case DiffVerdict::fail: return "fail";
        case DiffVerdict::mismatch: return "mismatch";
        case DiffVerdict::unreadable: return "unreadable";
    }
    return "unknown";
}

DiffVerdict judge(const DiffMetrics& m, const DiffTolerances& t) {
    const double pixels = static_cast<double>(m.pixels);
    if (m.nonfinite_pixels > 0 || m.max_error > t.hard_fail || m.psnr < t.psnr_min) return DiffVerdict::fail;
    const bool failures_allowed = m.failing_pixels <= t.allow_failures;
    if (!failures_allowed && static_cast<double>(m.failing_pixels) > t.fail_percent / 100.0 * pixels) {
        return DiffVerdict::fail;
    }
    if (t.perceptual && static_cast<double>(m.perceptual_failures) > t.fail_percent / 100.0 * pixels) {
        return DiffVerdict::fail;
    }
    if (m.max_error > t.hard_warn) return DiffVerdict::warning;
    // Failing pixels are warning pixels too; those excused by allow_failures
    // raise no warning (as in idiff), those excused by fail_percent do.
    const std::uint64_t excused = failures_allowed ? std::min(m.failing_pixels, m.warning_pixels) : 0;
    if (static_cast<double>(m.warning_pixels - excused) > t.warn_percent / 100.0 * pixels) return DiffVerdict::warning;
    return DiffVerdict::pass;
}

std::vector<ImagePart> parts_of(const std::filesystem::path& file) {
    std::vector<ImagePart> parts;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return parts;
    const CapturedStderr library_output;  // read_image reports what is wrong
    auto input = OIIO::ImageInput::open(file.string());
    if (!input) {
        OIIO::geterror();  // read_image reports it
        return parts;
    }
    for (int subimage = 0; input->seek_subimage(subimage, 0); ++subimage) {
        for (int miplevel = 0; input->seek_subimage(subimage, miplevel); ++miplevel) parts.push_back({subimage, miplevel});
    }
    return parts;
}

DiffResult compare_images(const std::filesystem::path& golden_file, const std::filesystem::path& actual_file,
                          const DiffTolerances& tolerances, ImagePart part) {
    DiffResult result;
    result.part = part;
    result.tolerances = tolerances;
    result.tolerances.warn = std::min(tolerances.warn, tolerances.fail);
    result.golden.file = golden_file;
    result.actual.file = actual_file;
    OIIO::ImageBuf golden, actual;
    if (!read_image("golden", golden_file, part, golden, result.golden, result.message, result.notes) ||
        !read_image("actual", actual_file, part, actual, result.actual, result.message, result.notes)) {
        result.verdict = DiffVerdict::unreadable;
        return result;
    }
    if (result.golden.width != result.actual.width || result.golden.height != result.actual.height) {
        result.verdict = DiffVerdict::mismatch;
        result.message = "the sizes differ: golden " + golden_file.string() + " is " + size_text(result.golden) +
                         ", actual " + actual_file.string() + " is " + size_text(result.actual);
        return result;
    }
    std::vector<int> golden_order = colour_channels(golden.spec());
    std::vector<int> actual_order = colour_channels(actual.spec());
    if (golden_order.size() != actual_order.size()) {
        result.verdict = DiffVerdict::mismatch;
        result.message = "the colour channel counts differ: golden " + golden_file.string() + " has " +
                         channel_list(result.golden, golden_order) + ", actual " + actual_file.string() + " has " +
                         channel_list(result.actual, actual_order);
        return result;
    }
    result.alpha_compared = golden.spec().alpha_channel >= 0 && actual.spec().alpha_channel >= 0;
    if (result.alpha_compared) {
        golden_order.push_back(golden.spec().alpha_channel);
        actual_order.push_back(actual.spec().alpha_channel);
    }
    for (int c : golden_order) result.compared_channels.push_back(result.golden.channels[c]);
    note_ignored_channels(result, result.golden, golden.spec().alpha_channel, golden_order);
    note_ignored_channels(result, result.actual, actual.spec().alpha_channel, actual_order);

    const OIIO::ImageBuf golden_selected = select_channels(golden, golden_order);
    const OIIO::ImageBuf actual_selected = select_channels(actual, actual_order);
    for (const OIIO::ImageBuf* selected : {&golden_selected, &actual_selected}) {
        if (selected->has_error()) {
            result.verdict = DiffVerdict::unreadable;
            result.message = selected->geterror();
            return result;
        }
    }
    measure(golden_selected, actual_selected, result);
    result.verdict = judge(result.metrics, result.tolerances);
    return result;
}

void write_difference_image(const std::filesystem::path& file, const DiffResult& result, bool absolute, float scale,
                            std::optional<Format> format) {
    const int compared = static_cast<int>(result.compared_channels.size());
    const int colours = compared - (result.alpha_compared ? 1 : 0);
    const std::size_t pixels = result.metrics.pixels;
    OIIO::ImageBuf image(OIIO::ImageSpec(result.golden.width, result.golden.height, colours, OIIO::TypeDesc::FLOAT));
    std::vector<float> values(pixels * colours);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < colours; ++c) {
            const float d = result.difference[p * compared + c];
            values[p * colours + c] = (absolute ? std::abs(d) : d) * scale;
        }
    }
    image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, values.data());
    write_buffer(file, image, format);
}

double heatmap_range(const DiffResult& result) {
    double largest_finite = 0.0;
    for (const float d : result.difference) {
        if (std::isfinite(d)) largest_finite = std::max(largest_finite, double(std::abs(d)));
    }
    return std::max(result.tolerances.fail, largest_finite);
}

OIIO::ImageBuf heatmap_image(const DiffResult& result) {
    const int compared = static_cast<int>(result.compared_channels.size());
    const std::size_t pixels = result.metrics.pixels;
    std::vector<float> errors(pixels, 0.0f);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < compared; ++c) {
            const float e = std::abs(result.difference[p * compared + c]);
            errors[p] = std::isnan(e) ? std::numeric_limits<float>::infinity() : std::max(errors[p], e);
        }
    }
    // Errors under the failure threshold stay dark; above it, the worst pixel
    // is the brightest. Non-finite errors (and any error over a range of 0) map to 1.
    const double range = heatmap_range(result);
    for (float& e : errors) e = e > 0.0f ? static_cast<float>(std::min(1.0, e / range)) : 0.0f;
    OIIO::ImageBuf error_image(OIIO::ImageSpec(result.golden.width, result.golden.height, 1, OIIO::TypeDesc::FLOAT));
    error_image.set_pixels(error_image.roi(), OIIO::TypeDesc::FLOAT, errors.data());
    OIIO::ImageBuf heatmap = OIIO::ImageBufAlgo::color_map(error_image, 0, "inferno");
    if (heatmap.has_error()) throw ImageError("the heat map: " + heatmap.geterror());
    heatmap.specmod().attribute("oiio:ColorSpace", "sRGB");
    return heatmap;
}

void write_heatmap(const std::filesystem::path& file, const DiffResult& result) {
    if (format_for(file) != Format::png) throw ImageError(file.string() + ": a heatmap is written as .png");
    OIIO::ImageBuf heatmap = heatmap_image(result);
    write_buffer(file, heatmap, Format::png);
}

}  // namespace xilight::diff
