#include "image/image_io.hpp"

#include "image/atomic_file.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>

namespace xilight::image {

float srgb_encode(float linear) {
    const float x = std::clamp(std::isnan(linear) ? 0.0f : linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(std::uint8_t code) {
    const float x = float(code) / 255.0f;
    return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

namespace {

// Writes the image to `out_file`'s temporary; errors name the target `file`.
void write_image_to(const AtomicFile& out_file, const std::filesystem::path& file, Format format, glm::uvec2 size,
                    const std::vector<float>& rgba, const Display& display) {
    const std::string temp = out_file.temporary().string();
    auto out = OIIO::ImageOutput::create(oiio_name(format));
    if (!out) throw ImageError(describe(file) + ": " + OIIO::geterror());
    const std::size_t pixels = std::size_t{size.x} * size.y;
    bool ok = false;
    if (is_float(format)) {
        OIIO::ImageSpec spec(static_cast<int>(size.x), static_cast<int>(size.y), 3, OIIO::TypeDesc::FLOAT);
        std::vector<float> rgb(pixels * 3);
        for (std::size_t i = 0; i < pixels; ++i)
            for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
        ok = out->open(temp, spec) && out->write_image(OIIO::TypeDesc::FLOAT, rgb.data());
    } else {
        OIIO::ImageSpec spec(static_cast<int>(size.x), static_cast<int>(size.y), 3, OIIO::TypeDesc::UINT8);
        std::vector<std::uint8_t> rgb(pixels * 3);
        for (std::size_t i = 0; i < pixels; ++i) {
            const glm::vec3 shown = display_linear({rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]}, display);
            for (int c = 0; c < 3; ++c)
                rgb[3 * i + c] = static_cast<std::uint8_t>(std::lround(srgb_encode(shown[c]) * 255.0f));
        }
        ok = out->open(temp, spec) && out->write_image(OIIO::TypeDesc::UINT8, rgb.data());
    }
    ok = out->close() && ok;
    if (!ok) throw ImageError(describe(file) + ": writing failed: " + out->geterror());
}

void write_text_to(const AtomicFile& out_file, const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(out_file.temporary(), std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw ImageError(describe(file) + ": cannot write");
}

}  // namespace

OutputFiles::OutputFiles() = default;
OutputFiles::~OutputFiles() = default;

void OutputFiles::add_image(const std::filesystem::path& file, glm::uvec2 size, const std::vector<float>& rgba,
                            std::optional<Format> format, const Display& display) {
    const Format chosen = format_for(file, format);
    pending_.push_back(std::make_unique<AtomicFile>(file, std::string(extension(chosen))));
    write_image_to(*pending_.back(), file, chosen, size, rgba, display);
}

void OutputFiles::add_text(const std::filesystem::path& file, const std::string& text) {
    pending_.push_back(std::make_unique<AtomicFile>(file));
    write_text_to(*pending_.back(), file, text);
}

void OutputFiles::commit() {
    for (const auto& file : pending_) {
        if (file->is_stream()) file->commit();
    }
    for (const auto& file : pending_) {
        if (!file->is_stream()) file->commit();
    }
    pending_.clear();
}

void write_image(const std::filesystem::path& file, glm::uvec2 size, const std::vector<float>& rgba) {
    OutputFiles out;
    out.add_image(file, size, rgba);
    out.commit();
}

void write_text_file(const std::filesystem::path& file, const std::string& text) {
    OutputFiles out;
    out.add_text(file, text);
    out.commit();
}

}  // namespace xilight::image
