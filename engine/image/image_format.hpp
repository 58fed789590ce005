// The image formats xilight writes, and how a render is stored in each:
// display formats (PNG, JPEG) as sRGB-encoded 8-bit, scene-referred formats
// (EXR, TIFF, Radiance HDR) as linear float radiance.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace xilight::image {

enum class Format { png, exr, jpeg, tiff, hdr };

// "png", "exr", "jpeg" or "jpg", "tiff" or "tif", "hdr" (any case); nullopt otherwise.
std::optional<Format> parse_format(std::string_view name);

// The format of an output: `chosen` (--format) when given, else the file's
// extension; a stream without one ("-", a FIFO, a device) is PNG. Throws
// ImageError naming the file for an extension it does not write.
Format format_for(const std::filesystem::path& file, std::optional<Format> chosen = std::nullopt);

// Linear float (EXR, TIFF, HDR), or sRGB-encoded 8-bit (PNG, JPEG).
bool is_float(Format format);

std::string_view extension(Format format);    // ".png", ".exr", ".jpg", ".tif", ".hdr"
std::string_view oiio_name(Format format);    // OpenImageIO's name of its writer: "png", "openexr", ...

// The names --format accepts, for help texts and messages.
inline constexpr std::string_view format_names = "png, exr, jpeg, tiff or hdr";

}  // namespace xilight::image
