// Decoding glTF texture images (PNG, JPEG: the formats glTF allows without
// extensions) from memory into 8-bit RGBA. OpenImageIO does the decoding, as
// it already writes the renderer's outputs: one image library, which reads
// 16-bit PNGs and greyscale or palette images too, and returns errors as text
// instead of printing them.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::image {

// what(): the problem, without the file (the caller names the file and image).
class TextureDecodeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct DecodedTexture {
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, rows top to bottom; alpha 255 when the file has none
};

// Larger images are refused before they are decoded: 8192 x 8192 is 256 MiB
// of RGBA, beyond what a scene's textures should take on a CPU device.
inline constexpr std::uint64_t max_texture_pixels = std::uint64_t(1) << 26;

// Throws TextureDecodeError for anything but a complete PNG or JPEG of at
// most max_texture_pixels pixels and 16384 on a side ("not a PNG or JPEG",
// "truncated or corrupt PNG: ...", "20000 x 20000 pixels, more than ...").
// What libpng or libjpeg print themselves is kept off stderr.
DecodedTexture decode_texture(std::span<const std::uint8_t> bytes);

}  // namespace xilight::image
