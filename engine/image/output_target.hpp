// Where an output file really goes. A regular file, or one that does not
// exist yet, is replaced atomically (AtomicFile). A symbolic link is followed
// to the file it names, which is replaced in its own folder, so the link
// stays. "-" is standard output. A character device or a FIFO, and a path
// that names the file standard output or standard error already is (say
// /dev/stdout while the output is redirected to a log), is a stream: written
// to directly, never replaced or removed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace xilight::image {

struct OutputTarget {
    enum class Kind { file, stream };
    Kind kind = Kind::file;
    std::filesystem::path file;  // file: the path to replace, links resolved; stream: the path to open
    int descriptor = -1;         // stream: 1 or 2 for standard output or error; -1: open `file`

    bool operator==(const OutputTarget&) const = default;
};

// Throws ImageError for a loop of symbolic links.
OutputTarget resolve_output(const std::filesystem::path& named);

// Why `named` cannot be written (its folder is missing; it is a folder, or a
// node that is neither a file nor a stream; a loop of links), or nullopt.
// AtomicFile throws it; a command checks it before doing any work.
std::optional<std::string> unwritable_target(const std::filesystem::path& named);

// Whether two outputs would land in one place: one file, or one stream.
bool same_destination(const std::filesystem::path& a, const std::filesystem::path& b);

// "standard output" for "-", else the path.
std::string describe(const std::filesystem::path& named);

}  // namespace xilight::image
