// Writing rendered images in any format of image_format.hpp: EXR, TIFF and
// HDR as linear float, PNG and JPEG as sRGB-encoded 8-bit. Files are written
// to a temporary name and then moved into place or copied into their stream
// (output_target.hpp), so a failed run never leaves a partial file or
// destroys an old one.
#pragma once

#include "image/display.hpp"
#include "image/image_format.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::image {

class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class AtomicFile;

// Outputs that belong together (an image and its stats, say): each is written
// to a temporary file beside its target at once, and commit() renames them all
// into place only after every one was written. A failure on the way (or
// destroying the set without commit()) leaves every target as it was.
class OutputFiles {
public:
    OutputFiles();
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    // `rgba`: width*height*4 linear floats, rows top to bottom. Alpha is
    // dropped. The format is `format`, else format_for(file). 8-bit formats
    // show it through `display`; float formats store it as it is.
    void add_image(const std::filesystem::path& file, glm::uvec2 size, const std::vector<float>& rgba,
                   std::optional<Format> format = std::nullopt, const Display& display = {});
    void add_text(const std::filesystem::path& file, const std::string& text);
    // Streams first, then the renames: a stream that cannot be written
    // leaves every file as it was. Throws ImageError.
    void commit();

private:
    std::vector<std::unique_ptr<AtomicFile>> pending_;
};

// One output on its own, atomically.
void write_image(const std::filesystem::path& file, glm::uvec2 size, const std::vector<float>& rgba);
void write_text_file(const std::filesystem::path& file, const std::string& text);

// The sRGB transfer function (IEC 61966-2-1) of one linear value, clamped to [0, 1].
float srgb_encode(float linear);
// Its inverse for an 8-bit code: the linear value whose encoding, rounded to
// 8 bits, is `code` (textures, window captures).
float srgb_decode(std::uint8_t code);

}  // namespace xilight::image
