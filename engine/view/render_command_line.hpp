// The `xilight render` command line that makes the image the viewer shows:
// every setting the viewer may have changed, floats with enough digits to
// read back bit for bit, so the render is the same image.
#pragma once

#include "image/display.hpp"
#include "render/settings.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace xilight::view {

// `binary` starts the line, so the script runs without xilight on PATH. The
// display is spelled out (its default depends on the scene).
std::string render_command_line(const std::filesystem::path& binary, const std::filesystem::path& scene,
                                const std::filesystem::path& output, const render::RenderSettings& settings,
                                const image::Display& display = {});

// The absolute path of the program running now (/proc/self/exe), or "xilight"
// where it cannot be read.
std::filesystem::path running_binary();

// The shortest text that reads back as exactly `value` ("%.9g" at most).
std::string exact(float value);

// `text` as one POSIX shell word.
std::string shell_quote(std::string_view text);

}  // namespace xilight::view
