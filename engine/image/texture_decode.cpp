#include "image/texture_decode.hpp"

#include "image/captured_stderr.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace xilight::image {

namespace {

constexpr std::uint32_t max_texture_side = 16384;

// glTF names the format by mimeType, but an image's bytes decide it: the
// signature picks the reader, so a mislabelled file still decodes or fails
// as what it is.
const char* format_of(std::span<const std::uint8_t> bytes) {
    static constexpr std::array<std::uint8_t, 8> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    static constexpr std::array<std::uint8_t, 3> jpeg{0xFF, 0xD8, 0xFF};
    if (bytes.size() >= png.size() && std::equal(png.begin(), png.end(), bytes.begin())) return "png";
    if (bytes.size() >= jpeg.size() && std::equal(jpeg.begin(), jpeg.end(), bytes.begin())) return "jpeg";
    return nullptr;
}

std::uint32_t read_u32_be(std::span<const std::uint8_t> bytes, std::size_t offset) {
    return std::uint32_t(bytes[offset]) << 24 | std::uint32_t(bytes[offset + 1]) << 16 |
           std::uint32_t(bytes[offset + 2]) << 8 | std::uint32_t(bytes[offset + 3]);
}

// A PNG's chunks must all lie within its bytes, up to IEND. Checked before
// libpng reads it: a truncated file is then named precisely, and libpng never
// runs out of data (its error path leaks what OpenImageIO's read callback
// holds, since it leaves by longjmp).
void check_png_chunks(std::span<const std::uint8_t> bytes) {
    std::size_t offset = 8;  // after the signature
    while (true) {
        if (bytes.size() - offset < 12) {
            throw TextureDecodeError("truncated PNG: it ends at byte " + std::to_string(bytes.size()) +
                                     " without its IEND chunk");
        }
        const std::uint32_t length = read_u32_be(bytes, offset);
        const std::string type(reinterpret_cast<const char*>(bytes.data() + offset + 4), 4);
        if (length > bytes.size() - offset - 12) {
            throw TextureDecodeError("truncated PNG: its " + type + " chunk at byte " + std::to_string(offset) +
                                     " holds " + std::to_string(length) + " bytes, but " +
                                     std::to_string(bytes.size() - offset - 12) + " remain");
        }
        if (type == "IEND") return;
        offset += 12 + std::size_t(length);
    }
}

std::string first_line(std::string text) {
    if (const auto end = text.find('\n'); end != std::string::npos) text.resize(end);
    return text.empty() ? "unknown error" : text;
}

// Greyscale, grey-alpha, RGB and RGBA as RGBA; extra channels are dropped.
std::vector<std::uint8_t> to_rgba(const std::vector<std::uint8_t>& pixels, std::size_t count, int channels) {
    std::vector<std::uint8_t> rgba(count * 4);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t* in = &pixels[i * std::size_t(channels)];
        std::uint8_t* out = &rgba[i * 4];
        if (channels <= 2) {
            out[0] = out[1] = out[2] = in[0];
            out[3] = channels == 2 ? in[1] : 255;
        } else {
            out[0] = in[0], out[1] = in[1], out[2] = in[2];
            out[3] = channels >= 4 ? in[3] : 255;
        }
    }
    return rgba;
}

}  // namespace

DecodedTexture decode_texture(std::span<const std::uint8_t> bytes) {
    const char* format = format_of(bytes);
    if (!format) throw TextureDecodeError("not a PNG or JPEG image (glTF allows no other without an extension)");
    const std::string kind = std::strcmp(format, "png") == 0 ? "PNG" : "JPEG";
    if (kind == "PNG") check_png_chunks(bytes);

    CapturedStderr quiet;  // libpng and libjpeg print their own warnings
    OIIO::Filesystem::IOMemReader reader(const_cast<std::uint8_t*>(bytes.data()), bytes.size());
    // The name only picks the reader; the bytes come through the proxy.
    // Colours as stored: glTF's alpha is not premultiplied.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    void* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto input = OIIO::ImageInput::open(std::string("texture.") + format, &config);
    if (!input) throw TextureDecodeError("corrupt " + kind + ": " + first_line(OIIO::geterror()));
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        throw TextureDecodeError(kind + " of " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                                 " pixels");
    }
    const auto width = std::uint32_t(spec.width), height = std::uint32_t(spec.height);
    if (width > max_texture_side || height > max_texture_side ||
        std::uint64_t(width) * height > max_texture_pixels) {
        throw TextureDecodeError(kind + " of " + std::to_string(width) + " x " + std::to_string(height) +
                                 " pixels, more than the 8192 x 8192 (and 16384 on a side) a texture may have");
    }
    const std::size_t count = std::size_t(width) * height;
    const int channels = std::min(spec.nchannels, 4);
    std::vector<std::uint8_t> pixels(count * std::size_t(channels));
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
        throw TextureDecodeError("truncated or corrupt " + kind + ": " + first_line(input->geterror()));
    }
    input->close();
    return {width, height, to_rgba(pixels, count, channels)};
}

}  // namespace xilight::image
