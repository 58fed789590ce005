// Data URIs in any letter case. RFC 2397 takes its media type from MIME, whose
// types and parameters are case-insensitive, and the "data:" scheme is too
// (RFC 3986). tinygltf compares the whole header byte for byte with
// "data:application/octet-stream;base64," and the like, and took
// "DATA:Application/Octet-Stream;BASE64,..." for a file name: "File not found".
#include "scene/gltf_context.hpp"

#include <cstring>

namespace xilight::scene::gltf {

namespace {

bool is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::size_t skip_space(std::span<const unsigned char> json, std::size_t i) {
    while (i < json.size() && is_space(json[i])) ++i;
    return i;
}

// The index of the quote that closes the string whose first byte is at
// `begin`, or json.size() when it is not closed.
std::size_t string_end(std::span<const unsigned char> json, std::size_t begin) {
    for (std::size_t i = begin; i < json.size(); ++i) {
        if (json[i] == '\\') ++i;
        else if (json[i] == '"') return i;
    }
    return json.size();
}

bool is_upper(unsigned char c) { return c >= 'A' && c <= 'Z'; }

// The upper-case letters of the header ("data:...," up to the comma) of the
// string [begin, end), when it is a data URI. The payload after the comma is
// left alone: base64 is case-sensitive. A header written with escapes
// ("\u0044ATA:") is left alone too; JSON writers do not escape letters.
void add_header_letters(std::span<const unsigned char> json, std::size_t begin, std::size_t end,
                        std::vector<std::size_t>& letters) {
    constexpr std::string_view scheme = "data:";
    if (end - begin < scheme.size()) return;
    for (std::size_t k = 0; k < scheme.size(); ++k) {
        if ((json[begin + k] | 0x20) != scheme[k]) return;  // ':' | 0x20 is ':'
    }
    std::vector<std::size_t> found;
    for (std::size_t i = begin; i < end && json[i] != ','; ++i) {
        if (json[i] == '\\') return;
        if (is_upper(json[i])) found.push_back(i);
    }
    letters.insert(letters.end(), found.begin(), found.end());
}

}  // namespace

std::vector<std::size_t> data_uri_upper_case_letters(std::span<const unsigned char> json) {
    std::vector<std::size_t> letters;
    for (std::size_t i = 0; i < json.size(); ++i) {
        if (json[i] != '"') continue;
        const std::size_t key_end = string_end(json, i + 1);
        const bool is_uri = key_end - (i + 1) == 3 && std::memcmp(json.data() + i + 1, "uri", 3) == 0;
        i = key_end;
        if (!is_uri) continue;
        // A member "uri": "...", not a value that happens to read "uri".
        std::size_t j = skip_space(json, key_end + 1);
        if (j >= json.size() || json[j] != ':') continue;
        j = skip_space(json, j + 1);
        if (j >= json.size() || json[j] != '"') continue;
        const std::size_t value_end = string_end(json, j + 1);
        add_header_letters(json, j + 1, value_end, letters);
        i = value_end;
    }
    return letters;
}

}  // namespace xilight::scene::gltf
