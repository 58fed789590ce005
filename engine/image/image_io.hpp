// Writing rendered images: EXR as linear float, PNG as sRGB-encoded 8-bit.
// Files are written to a temporary name beside the target and renamed into
// place, so a failed run never leaves a partial file or destroys an old one.
#pragma once

#include <glm/glm.hpp>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::image {

class ImageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The output formats, chosen by the file's extension (.png, .exr).
enum class Format { png, exr };
Format format_for(const std::filesystem::path& file);  // throws ImageError for other extensions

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

    // `rgba`: width*height*4 linear floats, rows top to bottom. Alpha is dropped.
    void add_image(const std::filesystem::path& file, glm::uvec2 size, const std::vector<float>& rgba);
    void add_text(const std::filesystem::path& file, const std::string& text);
    void commit();  // throws ImageError when a rename fails

private:
    std::vector<std::unique_ptr<AtomicFile>> pending_;
};

// One output on its own, atomically.
void write_image(const std::filesystem::path& file, glm::uvec2 size, const std::vector<float>& rgba);
void write_text_file(const std::filesystem::path& file, const std::string& text);

// The sRGB transfer function (IEC 61966-2-1) of one linear value, clamped to [0, 1].
float srgb_encode(float linear);

}  // namespace xilight::image
