#include "view/shader_reload.hpp"

#include "spirv/variant_sources.h"

#include <sstream>
#include <system_error>

namespace xilight::view {

ShaderReloader::ShaderReloader(std::filesystem::path folder) : folder_(std::move(folder)), seen_(stamps()) {}

ShaderReloader::Stamps ShaderReloader::stamps() const {
    Stamps result;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder_, error)) {
        if (!entry.is_regular_file(error)) continue;
        // Size as well as time: two writes within the clock's resolution still differ.
        result[entry.path().filename().string()] = {entry.last_write_time(error), entry.file_size(error)};
    }
    return result;
}

std::optional<ShaderReload> ShaderReloader::poll() {
    Stamps now = stamps();
    if (now == seen_) return std::nullopt;
    seen_ = std::move(now);
    return compile_all();
}

ShaderReload ShaderReloader::compile_all() const {
    render::ShaderCode code;
    std::string errors;
    // The variants shaders/CMakeLists.txt compiles at build time, with the same defines.
    for (std::size_t i = 0; i < shaders::variant_count; ++i) {
        const shaders::VariantSource& variant = shaders::variant_sources[i];
        std::vector<std::string> defines;
        std::istringstream words(variant.defines);
        for (std::string define; words >> define;) defines.push_back(define);
        CompiledShader shader = compiler_.compile(folder_ / variant.source, defines);
        if (shader.ok()) {
            code.modules[i] = std::move(shader.spirv);
            continue;
        }
        errors += variant.source;
        for (const std::string& d : defines) errors += " (" + d + ")";
        errors += ":\n" + shader.log;
        if (errors.back() != '\n') errors += '\n';
    }
    if (!errors.empty()) return {std::nullopt, errors};
    return {std::move(code), {}};
}

}  // namespace xilight::view
