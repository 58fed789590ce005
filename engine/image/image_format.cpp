#include "image/image_format.hpp"

#include "image/image_io.hpp"
#include "image/output_target.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace xilight::image {
namespace {

struct FormatInfo {
    Format format;
    std::array<std::string_view, 2> names;  // the --format names, which are also the extensions
    std::string_view oiio;
    bool linear_float;
};

constexpr std::array<FormatInfo, 5> formats{{
    {Format::png, {"png", "png"}, "png", false},
    {Format::exr, {"exr", "exr"}, "openexr", true},
    {Format::jpeg, {"jpg", "jpeg"}, "jpeg", false},
    {Format::tiff, {"tif", "tiff"}, "tiff", true},
    {Format::hdr, {"hdr", "hdr"}, "hdr", true},
}};

const FormatInfo& info(Format format) {
    return *std::find_if(formats.begin(), formats.end(), [&](const FormatInfo& f) { return f.format == format; });
}

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

}  // namespace

std::optional<Format> parse_format(std::string_view name) {
    const std::string wanted = lower(name);
    for (const FormatInfo& f : formats) {
        if (wanted == f.names[0] || wanted == f.names[1]) return f.format;
    }
    return std::nullopt;
}

Format format_for(const std::filesystem::path& file, std::optional<Format> chosen) {
    if (chosen) return *chosen;
    const std::string ext = file.extension().string();
    if (const auto format = parse_format(ext.empty() ? ext : ext.substr(1))) return *format;
    if (ext.empty() && resolve_output(file).kind == OutputTarget::Kind::stream) return Format::png;
    throw ImageError(file.string() + ": unsupported image type '" + ext + "' (use .png, .exr, .jpg, .tif or .hdr, or --format)");
}

bool is_float(Format format) { return info(format).linear_float; }
std::string_view extension(Format format) {
    static const std::array<std::string, 5> dotted = [] {
        std::array<std::string, 5> d;
        for (std::size_t i = 0; i < formats.size(); ++i) d[i] = "." + std::string(formats[i].names[0]);
        return d;
    }();
    return dotted[std::size_t(format)];
}
std::string_view oiio_name(Format format) { return info(format).oiio; }

}  // namespace xilight::image
