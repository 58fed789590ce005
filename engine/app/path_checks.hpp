// Checked before any work: no output may overwrite an input or another
// output. (Whether each output can be written at all is
// image::unwritable_target.)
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

// The message when two of `paths` (empty ones aside) name the same file or
// stream, through symbolic links and hard links too ("-" and /dev/stdout
// are one).
std::optional<std::string> same_file_twice(const std::vector<NamedPath>& paths);

}  // namespace xilight::app
