#include "diff/diff_report.hpp"

#include "diff/diff_images.hpp"
#include "image/image_io.hpp"

#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/strutil.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace xilight::diff {

using image::ImageError;
using image::srgb_encode;
using image::write_text_file;
namespace {

std::string escape(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string number(double value) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

// The PNG bytes of an image with values in [0, 1], base64-encoded for a data URI.
std::string png_base64(OIIO::ImageBuf& image) {
    std::string name = (std::filesystem::temp_directory_path() / "xilight-report-XXXXXX.png").string();
    const int fd = ::mkstemps(name.data(), 4);
    if (fd < 0) throw ImageError("the report: cannot create a temporary file");
    ::close(fd);
    const bool written = image.write(name, OIIO::TypeDesc::UINT8, "png");
    std::ifstream in(name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(name);
    if (!written) throw ImageError("the report: cannot encode an image: " + image.geterror());
    return OIIO::Strutil::base64_encode(bytes);
}

// One image's compared colour channels as a browser shows them: 8-bit files
// as stored, float files (linear) sRGB-encoded; grey as grey.
OIIO::ImageBuf display_image(const DiffResult& r, const DiffImageInfo& info, const std::vector<float>& values) {
    const int compared = int(r.compared_channels.size());
    const int colours = compared - (r.alpha_compared ? 1 : 0);
    std::vector<float> rgb(r.metrics.pixels * 3);
    for (std::size_t p = 0; p < r.metrics.pixels; ++p) {
        for (int c = 0; c < 3; ++c) {
            const float v = values[p * compared + std::min(c, colours - 1)];
            rgb[p * 3 + c] = info.linear ? srgb_encode(v) : std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f);
        }
    }
    OIIO::ImageBuf image(OIIO::ImageSpec(r.golden.width, r.golden.height, 3, OIIO::TypeDesc::FLOAT));
    image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
    return image;
}

// The heat map's colours from 0 (left) to its range (right).
OIIO::ImageBuf colour_scale() {
    constexpr int width = 256;
    std::vector<float> ramp(width);
    for (int x = 0; x < width; ++x) ramp[x] = float(x) / float(width - 1);
    OIIO::ImageBuf values(OIIO::ImageSpec(width, 1, 1, OIIO::TypeDesc::FLOAT));
    values.set_pixels(values.roi(), OIIO::TypeDesc::FLOAT, ramp.data());
    return OIIO::ImageBufAlgo::color_map(values, 0, "inferno");
}

std::string figure(OIIO::ImageBuf image, const std::string& caption) {
    return "<figure><img alt=\"" + escape(caption) + "\" src=\"data:image/png;base64," + png_base64(image) +
           "\"><figcaption>" + escape(caption) + "</figcaption></figure>\n";
}

std::string row(const std::string& name, const std::string& value) {
    return "<tr><th>" + escape(name) + "</th><td>" + escape(value) + "</td></tr>\n";
}

std::string image_row(const std::string& role, const DiffImageInfo& info) {
    std::string channels;
    for (const std::string& c : info.channels) channels += (channels.empty() ? "" : ", ") + c;
    const std::string size = info.channels.empty() ? "unread" : std::to_string(info.width) + "x" + std::to_string(info.height);
    return row(role, info.file.string() + ": " + size + (channels.empty() ? "" : ", " + channels));
}

std::string values_text(const std::vector<float>& values) {
    std::string text;
    for (const float v : values) text += (text.empty() ? "" : ", ") + number(v);
    return text;
}

// The heat map's scale: the colours, 0 and the range under them, and where --fail lies on it.
std::string scale_figure(const DiffResult& r) {
    const double range = heatmap_range(r);
    OIIO::ImageBuf colours = colour_scale();
    std::string html = "<figure class=\"scale\"><img class=\"bar\" alt=\"heat map colour scale\" "
                       "src=\"data:image/png;base64," + png_base64(colours) + "\"><div class=\"ticks\"><span>0</span>";
    if (r.tolerances.fail > 0.0 && r.tolerances.fail < range) {
        const double at = 100.0 * r.tolerances.fail / range;
        html += "<span class=\"fail\" style=\"left:" + number(at) + "%\">--fail " + number(r.tolerances.fail) + "</span>";
    }
    html += "<span class=\"end\">" + number(range) + "</span></div><figcaption>heat map scale: largest channel "
            "difference of each pixel, black 0 to pale yellow " + number(range) +
            " (the larger of --fail and the max error); NaN and infinite differences at the top</figcaption></figure>\n";
    return html;
}

std::string section(const DiffResult& r) {
    const DiffMetrics& m = r.metrics;
    const DiffTolerances& t = r.tolerances;
    std::string html = std::string(report_section_begin) + "\n<section><h2>" + escape(r.golden.file.string()) +
                       " vs " + escape(r.actual.file.string()) + ": <span class=\"" +
                       std::string(verdict_name(r.verdict)) + "\">" + std::string(verdict_name(r.verdict)) +
                       "</span></h2>\n";
    if (!r.message.empty()) html += "<p>" + escape(r.message) + "</p>\n";
    html += "<table>\n" + image_row("golden", r.golden) + image_row("actual", r.actual);
    if (r.part.subimage != 0 || r.part.miplevel != 0) {
        html += row("part", "subimage " + std::to_string(r.part.subimage) + ", MIP level " + std::to_string(r.part.miplevel));
    }
    if (r.compared()) {
        const double pixels = double(m.pixels);
        html += row("mean error", number(m.mean_error)) + row("RMS error", number(m.rms_error)) +
                row("PSNR", number(m.psnr) + " dB") +
                row("max error", number(m.max_error) + " at (" + std::to_string(m.max_x) + ", " +
                                     std::to_string(m.max_y) + ") " + m.max_channel) +
                row("worst pixel", "golden " + values_text(m.golden_at_max) + "; actual " + values_text(m.actual_at_max)) +
                row("failing pixels", std::to_string(m.failing_pixels) + " of " + std::to_string(m.pixels) + " (" +
                                          number(100.0 * double(m.failing_pixels) / pixels) + "%) over --fail " +
                                          number(t.fail)) +
                row("warning pixels", std::to_string(m.warning_pixels) + " (" +
                                          number(100.0 * double(m.warning_pixels) / pixels) + "%) over --warn " +
                                          number(t.warn));
        if (m.nonfinite_pixels > 0) html += row("non-finite pixels", std::to_string(m.nonfinite_pixels));
        if (t.perceptual) html += row("perceptual failures", std::to_string(m.perceptual_failures));
    }
    html += row("tolerances", "--fail " + number(t.fail) + " --failpercent " + number(t.fail_percent) + " --hardfail " +
                                  number(t.hard_fail) + " --allowfailures " + std::to_string(t.allow_failures) +
                                  " --warn " + number(t.warn) + " --warnpercent " + number(t.warn_percent) +
                                  " --hardwarn " + number(t.hard_warn) + " --psnr-min " + number(t.psnr_min));
    for (const std::string& note : r.notes) html += row("note", note);
    html += "</table>\n";
    if (r.compared()) {
        html += figure(display_image(r, r.golden, r.golden_values), "golden") +
                figure(display_image(r, r.actual, r.actual_values), "actual") + figure(heatmap_image(r), "heat map") +
                scale_figure(r);
    }
    return html + "</section>\n" + report_section_end + "\n";
}

}  // namespace

void write_diff_report(const std::filesystem::path& folder, const DiffResult& result) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (!std::filesystem::is_directory(folder, ec)) throw ImageError(folder.string() + ": cannot create the folder");
    const std::string page =
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>xilight diff: " +
        std::string(verdict_name(result.verdict)) + "</title>\n<style>\n"
        "body{font-family:sans-serif;margin:1em} table{border-collapse:collapse;margin:0.5em 0}\n"
        "th,td{text-align:left;padding:2px 8px;border-bottom:1px solid #ddd;font-weight:normal} th{color:#555}\n"
        "figure{display:inline-block;margin:4px;vertical-align:top}\n"
        "figure img{image-rendering:pixelated;width:256px}\n"
        "figure.scale img.bar{height:16px;width:256px;display:block}\n"
        ".ticks{position:relative;width:256px;height:1.2em;font-size:80%}\n"
        ".ticks span{position:absolute;left:0} .ticks span.end{left:auto;right:0}\n"
        ".ticks span.fail{transform:translateX(-50%);border-left:1px solid #000;padding-left:2px}\n"
        "figure.scale figcaption{max-width:256px;font-size:80%}\n"
        ".pass{color:#080} .warning{color:#a60} .fail,.mismatch,.unreadable{color:#c00}\n"
        "</style></head><body>\n<h1>xilight diff</h1>\n" +
        section(result) + "</body></html>\n";
    write_text_file(folder / "report.html", page);
}

}  // namespace xilight::diff
