// Small PNG files for the loader's texture tests, written here (stored,
// uncompressed zlib blocks) so the tests need no image library.
#pragma once

#include <cstdint>
#include <vector>

namespace xilight::scene::test {

// An 8-bit RGBA PNG of `width` x `height` pixels, rows top to bottom.
std::vector<unsigned char> encode_png(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba);

// A PNG whose header claims `width` x `height` pixels but holds one row of data.
std::vector<unsigned char> png_claiming(std::uint32_t width, std::uint32_t height);

}  // namespace xilight::scene::test
