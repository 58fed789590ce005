// Reading the file and handing it to tinygltf (the Debian shared library, so no
// translation unit here defines TINYGLTF_IMPLEMENTATION).
#include "scene/gltf_context.hpp"
#include "scene/gltf_draco.hpp"
#include "scene/gltf_extensions.hpp"
#include "scene/gltf_meshopt.hpp"
#include "scene/gltf_textures.hpp"
#include "scene/scene.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

namespace xilight::scene::gltf {

namespace {

constexpr std::uint32_t glb_magic = 0x46546C67;       // "glTF"
constexpr std::uint32_t glb_json_chunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t glb_bin_chunk = 0x004E4942;   // "BIN\0"
constexpr std::size_t glb_header_size = 12;
constexpr std::size_t glb_chunk_header_size = 8;

// tinygltf converts JSON values (extras, extensions) recursively: deeper
// nesting overflows the stack. glTF itself nests a handful of levels.
constexpr int max_json_depth = 256;

// External buffers and images larger than this are refused, like scene files.
constexpr std::uint64_t max_external_file_size = std::numeric_limits<unsigned int>::max();


std::uint32_t read_u32_le(std::span<const unsigned char> bytes, std::size_t offset) {
    return std::uint32_t(bytes[offset]) | std::uint32_t(bytes[offset + 1]) << 8 |
           std::uint32_t(bytes[offset + 2]) << 16 | std::uint32_t(bytes[offset + 3]) << 24;
}

bool is_glb(std::span<const unsigned char> bytes) { return bytes.size() >= 4 && read_u32_le(bytes, 0) == glb_magic; }

// tinygltf checks the GLB layout too, but lets a BIN chunk header's length
// reach up to 8 bytes past the data; these checks also name the problem precisely.
void check_glb_layout(const std::filesystem::path& file, std::span<const unsigned char> bytes) {
    const std::size_t size = bytes.size();
    if (size < glb_header_size + glb_chunk_header_size) {
        throw_scene_error(file, "truncated .glb: " + std::to_string(size) + " bytes, less than the 20-byte headers");
    }
    const std::uint32_t version = read_u32_le(bytes, 4);
    if (version != 2) throw_scene_error(file, ".glb container version " + std::to_string(version) + ", expected 2");
    const std::uint64_t declared = read_u32_le(bytes, 8);
    if (declared > size) {
        throw_scene_error(file, "truncated .glb: the header declares " + std::to_string(declared) + " bytes, the file has " +
                                    std::to_string(size));
    }
    // The JSON chunk must lie within the declared length (found by fuzzing).
    if (declared < glb_header_size + glb_chunk_header_size) {
        throw_scene_error(file, "invalid .glb: the header declares " + std::to_string(declared) +
                                    " bytes, less than the 20-byte headers");
    }
    std::uint64_t offset = glb_header_size;
    for (int chunk = 0; offset < declared; ++chunk) {
        if (declared - offset < glb_chunk_header_size) {
            throw_scene_error(file, "truncated .glb: chunk " + std::to_string(chunk) + " header is cut off");
        }
        const std::uint64_t length = read_u32_le(bytes, std::size_t(offset));
        const std::uint32_t type = read_u32_le(bytes, std::size_t(offset) + 4);
        if (chunk == 0 && type != glb_json_chunk) throw_scene_error(file, "invalid .glb: the first chunk is not JSON");
        if (chunk == 1 && type != glb_bin_chunk) throw_scene_error(file, "invalid .glb: the second chunk is not BIN");
        const std::uint64_t available = declared - offset - glb_chunk_header_size;
        if (length > available) {
            throw_scene_error(file, std::string("truncated .glb: the ") + (chunk == 0 ? "JSON" : "BIN") + " chunk declares " +
                                        std::to_string(length) + " bytes, only " + std::to_string(available) + " follow");
        }
        offset += glb_chunk_header_size + length;
    }
}

// Counts brackets outside strings; stops at the first level too deep.
void check_json_nesting(const std::filesystem::path& file, std::span<const unsigned char> json) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (const unsigned char c : json) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_json_depth) {
                throw_scene_error(file, "the JSON nests deeper than " + std::to_string(max_json_depth) + " levels");
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

// The JSON of a .glb: its first chunk, which check_glb_layout has bounded.
std::span<const unsigned char> glb_json(std::span<const unsigned char> bytes) {
    const std::size_t length = read_u32_le(bytes, glb_header_size);
    return bytes.subspan(glb_header_size + glb_chunk_header_size, length);
}

std::span<const unsigned char> json_of(std::span<const unsigned char> bytes, bool glb) {
    return glb ? glb_json(bytes) : bytes;
}

void write_u32_le(std::vector<unsigned char>& bytes, std::size_t at, std::uint32_t v) {
    for (int b = 0; b < 4; ++b) bytes[at + std::size_t(b)] = static_cast<unsigned char>(v >> (8 * b));
}

// The file's bytes with `document` as their JSON: a .gltf is the JSON; a .glb
// gets a new JSON chunk (padded with spaces to 4 bytes) before its old BIN chunk.
std::vector<unsigned char> with_json(std::span<const unsigned char> bytes, bool glb, const nlohmann::json& document) {
    std::string text = document.dump();
    if (!glb) return std::vector<unsigned char>(text.begin(), text.end());
    while (text.size() % 4 != 0) text.push_back(' ');
    const std::size_t rest = glb_header_size + glb_chunk_header_size + glb_json(bytes).size();
    std::vector<unsigned char> out(bytes.begin(), bytes.begin() + glb_header_size + glb_chunk_header_size);
    out.insert(out.end(), text.begin(), text.end());
    out.insert(out.end(), bytes.begin() + std::ptrdiff_t(std::min(rest, bytes.size())), bytes.end());
    write_u32_le(out, 8, std::uint32_t(out.size()));
    write_u32_le(out, glb_header_size, std::uint32_t(text.size()));
    return out;
}

// Skins without inverseBindMatrices, which glTF allows (identity matrices)
// and Debian's tinygltf refuses ("property is missing"), given -1: no
// accessor, as gltf_deformation.cpp reads it. Whether any was changed.
bool mark_identity_inverse_binds(nlohmann::json& document) {
    if (!document.contains("skins") || !document["skins"].is_array()) return false;
    bool changed = false;
    for (nlohmann::json& skin : document["skins"]) {
        if (skin.is_object() && !skin.contains("inverseBindMatrices")) {
            skin["inverseBindMatrices"] = -1;
            changed = true;
        }
    }
    return changed;
}

// What tinygltf would refuse, changed in a copy of the document: the
// accessors of Draco primitives given a buffer view (gltf_draco.hpp),
// meshopt's empty fallback buffers a stand-in (gltf_meshopt.hpp), skins
// without inverse bind matrices marked. None when nothing needs it; the copy
// is made only for a file that names either extension or has skins.
std::optional<nlohmann::json> rewritten_for_tinygltf(std::span<const unsigned char> json, const nlohmann::json& document) {
    const std::string_view text(reinterpret_cast<const char*>(json.data()), json.size());
    if (!document.is_object() || (text.find(draco_extension) == std::string_view::npos &&
                                  text.find(meshopt_extension) == std::string_view::npos && !document.contains("skins"))) {
        return std::nullopt;
    }
    nlohmann::json rewritten = document;
    const bool draco = place_draco_accessors(rewritten);
    const bool meshopt = stand_in_for_meshopt_fallbacks(rewritten);
    const bool skins = mark_identity_inverse_binds(rewritten);
    if (!draco && !meshopt && !skins) return std::nullopt;
    return rewritten;
}

// File callbacks for tinygltf's external buffers and images: only regular
// files are opened, with O_NONBLOCK, so a URI naming a FIFO or a device
// cannot block the loader or feed it endless data.
bool external_file_exists(const std::string& path, void*) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0;
}

std::string external_file_path(const std::string& path, void*) { return path; }

bool read_external_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        *err += std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    struct stat info {};
    bool ok = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && std::uint64_t(info.st_size) <= max_external_file_size;
    if (!ok) {
        *err += S_ISREG(info.st_mode) ? "larger than 4 GiB" : "not a regular file";
    } else {
        out->resize(std::size_t(info.st_size));
        std::size_t done = 0;
        while (ok && done < out->size()) {
            const ssize_t n = ::read(fd, out->data() + done, out->size() - done);
            ok = n > 0;
            if (ok) done += std::size_t(n);
        }
        if (!ok) *err += "read error";
    }
    ::close(fd);
    return ok;
}

bool refuse_writing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err += "the loader never writes files";
    return false;
}

// tinygltf quotes whole values in its messages, a data URI of megabytes too.
constexpr std::size_t max_message_length = 300;

// One line per message, so each becomes one warning or one part of the error.
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (line.size() > max_message_length) {
            line = line.substr(0, max_message_length) + "... (" + std::to_string(line.size()) + " characters)";
        }
        if (!line.empty()) lines.push_back(line);
    }
    return lines;
}

std::string join(const std::vector<std::string>& lines, std::string_view separator) {
    std::string joined;
    for (const auto& line : lines) {
        if (!joined.empty()) joined += separator;
        joined += line;
    }
    return joined;
}

// glTF's major version decides the format; 2.x files are read (a minor
// version only adds what older readers may ignore).
void check_version(const std::filesystem::path& file, const tinygltf::Model& model) {
    const std::string& version = model.asset.version;
    if (version.rfind("2.", 0) != 0) {
        throw_scene_error(file, "asset.version is '" + version + "'; only glTF 2.x files can be read");
    }
}

}  // namespace

void throw_scene_error(const std::filesystem::path& file, std::string_view problem) {
    throw SceneError(file.string() + ": " + std::string(problem));
}

std::string describe(std::string_view kind, int index, const std::string& name) {
    std::string text = std::string(kind) + " " + std::to_string(index);
    if (!name.empty()) text += " '" + name + "'";
    return text;
}

std::vector<unsigned char> read_file(const std::filesystem::path& file) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (!std::filesystem::exists(status)) throw_scene_error(file, "cannot open file: no such file");
    if (!std::filesystem::is_regular_file(status)) throw_scene_error(file, "cannot open file: not a regular file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw_scene_error(file, std::string("cannot open file: ") + std::strerror(errno));
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw_scene_error(file, "read error");
    return bytes;
}

tinygltf::Model parse_document(std::span<const unsigned char> bytes, const std::filesystem::path& file,
                               std::vector<std::string>& warnings) {
    if (bytes.empty()) throw_scene_error(file, "the file is empty");
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw_scene_error(file, "the file is larger than 4 GiB");
    const std::string base_dir = file.parent_path().string();

    // tinygltf reads data URIs in lower case only: lower their headers, in a
    // copy, when the file has any other spelling.
    std::vector<unsigned char> lowered;
    const bool glb = is_glb(bytes);
    if (glb) check_glb_layout(file, bytes);
    const std::span<const unsigned char> json = glb ? glb_json(bytes) : bytes;
    if (const auto letters = data_uri_upper_case_letters(json); !letters.empty()) {
        const std::size_t json_offset = std::size_t(json.data() - bytes.data());
        lowered.assign(bytes.begin(), bytes.end());
        for (const std::size_t i : letters) lowered[json_offset + i] = static_cast<unsigned char>(json[i] | 0x20);
        bytes = lowered;
    }

    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(&keep_image_bytes, nullptr);
    parser.SetFsCallbacks({&external_file_exists, &external_file_path, &read_external_file, &refuse_writing, nullptr});
    tinygltf::Model model;
    std::string error;
    std::string warning;
    bool parsed = false;
    try {
        const std::span<const unsigned char> json_text = json_of(bytes, glb);
        check_json_nesting(file, json_text);  // before parsing: a deep nest would exhaust the stack
        const nlohmann::json document = nlohmann::json::parse(json_text.begin(), json_text.end(), nullptr, false);
        check_property_types(file, document);
        std::vector<unsigned char> rewritten_bytes;
        if (const auto rewritten = rewritten_for_tinygltf(json_text, document)) {
            rewritten_bytes = with_json(bytes, glb, *rewritten);
            bytes = rewritten_bytes;
        }
        if (glb) {
            parsed = parser.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                 static_cast<unsigned int>(bytes.size()), base_dir);
        } else {
            parsed = parser.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                                static_cast<unsigned int>(bytes.size()), base_dir);
        }
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& e) {
        // tinygltf reports some malformed input (e.g. empty buffers) by throwing.
        throw_scene_error(file, std::string("glTF parse error: ") + e.what());
    }

    // tinygltf may report an error yet return true (e.g. a property of the wrong type).
    const auto error_lines = lines_of(error);
    if (!parsed || !error_lines.empty()) {
        const auto why = !error_lines.empty() ? error_lines : lines_of(warning);
        throw_scene_error(file, why.empty() ? "glTF parse error" : join(why, "; "));
    }
    check_version(file, model);
    decode_meshopt_buffer_views(file, model);
    for (auto& line : lines_of(warning)) warnings.push_back(std::move(line));
    warn_of_unread_extensions(model.extensionsUsed, warnings);
    return model;
}

}  // namespace xilight::scene::gltf
