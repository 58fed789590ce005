// Checks of the files a command reads and writes, made before any work, so
// that a run which could not write all of its outputs replaces none of them
// and no output overwrites an input or another output.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace xilight::app {

struct NamedPath {
    std::string role;  // how the message names it: "-o", "--stats", "the scene"
    std::filesystem::path path;
};

// The message when two of `paths` (empty ones aside) name the same file,
// through symbolic links and hard links too.
std::optional<std::string> same_file_twice(const std::vector<NamedPath>& paths);

// The message when an output cannot be written: its folder is missing, or it
// exists and is not a regular file (a folder, a FIFO, a device).
std::optional<std::string> unwritable_output(const std::filesystem::path& output);

}  // namespace xilight::app
