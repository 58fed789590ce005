#include "app/path_checks.hpp"

#include "image/output_target.hpp"

namespace xilight::app {

std::optional<std::string> same_file_twice(const std::vector<NamedPath>& paths) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
        for (std::size_t j = i + 1; j < paths.size(); ++j) {
            if (paths[i].path.empty() || paths[j].path.empty()) continue;
            if (image::same_destination(paths[i].path, paths[j].path)) {
                return paths[i].role + " and " + paths[j].role + " name the same file, " +
                       image::describe(paths[j].path) + "; one would overwrite the other";
            }
        }
    }
    return std::nullopt;
}

}  // namespace xilight::app
