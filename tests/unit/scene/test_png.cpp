#include "test_png.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace xilight::scene::test {

namespace {

std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc = 0xFFFFFFFFu) {
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc;
}

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

void chunk(std::vector<unsigned char>& png, const char* type, const std::vector<unsigned char>& data) {
    put_u32(png, std::uint32_t(data.size()));
    const std::size_t start = png.size();
    png.insert(png.end(), type, type + 4);
    png.insert(png.end(), data.begin(), data.end());
    put_u32(png, crc32(png.data() + start, png.size() - start) ^ 0xFFFFFFFFu);
}

// zlib stream of stored blocks.
std::vector<unsigned char> zlib_stored(const std::vector<unsigned char>& raw) {
    std::vector<unsigned char> z{0x78, 0x01};
    std::size_t done = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - done);
        z.push_back(done + n == raw.size() ? 1 : 0);
        z.push_back(static_cast<unsigned char>(n));
        z.push_back(static_cast<unsigned char>(n >> 8));
        z.push_back(static_cast<unsigned char>(~n));
        z.push_back(static_cast<unsigned char>(~n >> 8));
        z.insert(z.end(), raw.begin() + long(done), raw.begin() + long(done + n));
        done += n;
    } while (done < raw.size());
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    put_u32(z, (b << 16) | a);
    return z;
}

std::vector<unsigned char> png_of(std::uint32_t width, std::uint32_t height, const std::vector<unsigned char>& rows) {
    std::vector<unsigned char> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<unsigned char> header;
    put_u32(header, width);
    put_u32(header, height);
    header.insert(header.end(), {8, 6, 0, 0, 0});  // 8-bit RGBA, no interlace
    chunk(png, "IHDR", header);
    chunk(png, "IDAT", zlib_stored(rows));
    chunk(png, "IEND", {});
    return png;
}

}  // namespace

std::vector<unsigned char> encode_png(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba) {
    std::vector<unsigned char> rows;
    for (std::uint32_t y = 0; y < height; ++y) {
        rows.push_back(0);  // filter: none
        const auto row = rgba.begin() + long(std::size_t(y) * width * 4);
        rows.insert(rows.end(), row, row + long(width) * 4);
    }
    return png_of(width, height, rows);
}

std::vector<unsigned char> png_claiming(std::uint32_t width, std::uint32_t height) {
    return png_of(width, height, std::vector<unsigned char>(1 + std::size_t(4) * 16, 0));
}

}  // namespace xilight::scene::test
