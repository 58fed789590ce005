#include "support/base64.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace xilight::test {
namespace {
constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::uint32_t sextet(char c) {
    const char* end = alphabet + 64;
    const char* found = std::find(alphabet, end, c);
    if (found == end) throw std::invalid_argument(std::string("base64: '") + c + "' is not in the alphabet");
    return std::uint32_t(found - alphabet);
}
}

std::string base64_encode(const std::vector<unsigned char>& bytes) {
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);  // bytes in this group
        std::uint32_t group = 0;
        for (std::size_t k = 0; k < 3; ++k) group = group << 8 | (k < n ? std::uint32_t(bytes[i + k]) : 0u);
        for (std::size_t c = 0; c < 4; ++c) text.push_back(c <= n ? alphabet[(group >> (18 - 6 * c)) & 63u] : '=');
    }
    return text;
}

std::vector<unsigned char> base64_decode(const std::string& text) {
    if (text.size() % 4 != 0) throw std::invalid_argument("base64: length " + std::to_string(text.size()) + " is not a multiple of 4");
    std::vector<unsigned char> bytes;
    bytes.reserve(text.size() / 4 * 3);
    for (std::size_t i = 0; i < text.size(); i += 4) {
        const std::size_t padding = std::size_t(text[i + 3] == '=') + std::size_t(text[i + 2] == '=');
        if (padding > 0 && i + 4 != text.size()) throw std::invalid_argument("base64: '=' before the end");
        std::uint32_t group = 0;
        for (std::size_t c = 0; c < 4; ++c) group = group << 6 | (c < 4 - padding ? sextet(text[i + c]) : 0u);
        for (std::size_t k = 0; k < 3 - padding; ++k) bytes.push_back(static_cast<unsigned char>(group >> (16 - 8 * k)));
    }
    return bytes;
}

}
