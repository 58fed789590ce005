// How text from outside (file names, names and messages from a glTF file,
// tinygltf's and OpenImageIO's messages, the environment) is put into a line
// on a terminal or in a log: as one line of valid UTF-8, whatever its bytes.
#pragma once

#include <string>
#include <string_view>

namespace xilight::text {

// `text` as one line of valid UTF-8 without control characters: a newline
// becomes "\n"; every other control character (C0, DEL and C1) and every byte
// that is not part of a well-formed UTF-8 sequence (RFC 3629: no overlong
// forms, surrogates or code points past U+10FFFF) becomes "\xNN", byte by
// byte. So a file name holding a newline cannot split an error across lines,
// an escape sequence cannot reach the terminal, and a log stays UTF-8.
std::string one_line(std::string_view text);

}  // namespace xilight::text
