#include "app/path_checks.hpp"

#include <system_error>

namespace xilight::app {
namespace {

// Whether a and b are one file: equivalent() for files that exist (hard
// links), else the same path once symbolic links and ".." are resolved.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec)) return true;
    const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(a, ec), ec);
    const auto cb = std::filesystem::weakly_canonical(std::filesystem::absolute(b, ec), ec);
    return !ca.empty() && ca == cb;
}

}  // namespace

std::optional<std::string> same_file_twice(const std::vector<NamedPath>& paths) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
        for (std::size_t j = i + 1; j < paths.size(); ++j) {
            if (paths[i].path.empty() || paths[j].path.empty()) continue;
            if (same_file(paths[i].path, paths[j].path)) {
                return paths[i].role + " and " + paths[j].role + " name the same file, " + paths[j].path.string() +
                       "; one would overwrite the other";
            }
        }
    }
    return std::nullopt;
}

}  // namespace xilight::app
