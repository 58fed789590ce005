#include "text/one_line.hpp"

#include <cstdio>

namespace xilight::text {
namespace {

bool is_continuation(unsigned char byte) { return (byte & 0xc0) == 0x80; }

// The length of the well-formed UTF-8 sequence at `at` (RFC 3629, table 3-7 of
// the Unicode standard), or 0 when the bytes there do not form one.
std::size_t sequence_length(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
    const unsigned char lead = byte(0);
    if (lead < 0x80) return 1;
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xbf;  // the range of the second byte
    if (lead >= 0xc2 && lead <= 0xdf) {
        length = 2;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        length = 3;
        if (lead == 0xe0) low = 0xa0;   // not overlong
        if (lead == 0xed) high = 0x9f;  // not a surrogate
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        length = 4;
        if (lead == 0xf0) low = 0x90;   // not overlong
        if (lead == 0xf4) high = 0x8f;  // not past U+10FFFF
    } else {
        return 0;  // a continuation byte, C0, C1 or F5 to FF
    }
    if (text.size() - at < length || byte(1) < low || byte(1) > high) return 0;
    for (std::size_t k = 2; k < length; ++k) {
        if (!is_continuation(byte(k))) return 0;
    }
    return length;
}

// C0, DEL, and C1 (U+0080 to U+009F, encoded as C2 80 to C2 9F), which some
// terminals obey as they obey ESC.
bool is_control(std::string_view sequence) {
    const auto lead = static_cast<unsigned char>(sequence[0]);
    if (sequence.size() == 1) return lead < 0x20 || lead == 0x7f;
    return sequence.size() == 2 && lead == 0xc2 && static_cast<unsigned char>(sequence[1]) < 0xa0;
}

void append_escaped(std::string& line, unsigned char byte) {
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
    line += escaped;
}

}  // namespace

std::string one_line(std::string_view text) {
    std::string line;
    line.reserve(text.size());
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t length = sequence_length(text, at);
        if (length == 0) {
            append_escaped(line, static_cast<unsigned char>(text[at]));  // then resynchronise at the next byte
            ++at;
            continue;
        }
        const std::string_view sequence = text.substr(at, length);
        if (sequence == "\n") {
            line += "\\n";
        } else if (is_control(sequence)) {
            for (const char c : sequence) append_escaped(line, static_cast<unsigned char>(c));
        } else {
            line += sequence;
        }
        at += length;
    }
    return line;
}

}  // namespace xilight::text
