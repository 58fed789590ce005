// Hot reload of the frame's shaders: watches a shaders/ folder and, when a
// file in it changes, compiles every frame shader again (an edit to an
// included file reaches all that include it), as the build would.
#pragma once

#include "render/pipelines.hpp"
#include "view/glsl_compiler.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace xilight::view {

struct ShaderReload {
    std::optional<render::ShaderCode> code;  // set when every shader compiled
    std::string errors;                      // otherwise the compiler's messages, each naming its file
};

class ShaderReloader {
public:
    // Takes the folder's current contents as the starting point.
    explicit ShaderReloader(std::filesystem::path folder);

    // nullopt while nothing in the folder changed since the last call.
    std::optional<ShaderReload> poll();

    const std::filesystem::path& folder() const { return folder_; }

    // Every line of shaders/variants.txt compiled from the folder's sources.
    ShaderReload compile_all() const;

private:
    using Stamps = std::map<std::string, std::pair<std::filesystem::file_time_type, std::uintmax_t>>;
    Stamps stamps() const;

    std::filesystem::path folder_;
    GlslCompiler compiler_;
    Stamps seen_;
};

}  // namespace xilight::view
