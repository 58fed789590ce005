// Base64 (RFC 4648, with '=' padding) for tests that write or rewrite glTF
// buffers held in data URIs. The engine never encodes; tinygltf decodes the
// files it reads.
#pragma once

#include <string>
#include <vector>

namespace xilight::test {

std::string base64_encode(const std::vector<unsigned char>& bytes);

// Throws std::invalid_argument on a character outside the alphabet or a
// length that is not a multiple of 4.
std::vector<unsigned char> base64_decode(const std::string& text);

}
