#include "view/shader_reload.hpp"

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
    auto build = [&](const char* file, std::vector<std::string> defines, std::vector<std::uint32_t>& into) {
        CompiledShader shader = compiler_.compile(folder_ / file, defines);
        if (shader.ok()) {
            into = std::move(shader.spirv);
            return;
        }
        errors += std::string(file);
        for (const std::string& d : defines) errors += " (" + d + ")";
        errors += ":\n" + shader.log;
        if (!errors.empty() && errors.back() != '\n') errors += '\n';
    };
    build("forward.vert", {}, code.forward_vert);
    // The variants shaders/CMakeLists.txt compiles at build time.
    for (int technique = 0; technique < 6; ++technique) {
        for (int probes = 0; probes < 2; ++probes) {
            build("forward.frag", {"TECHNIQUE=" + std::to_string(technique), "PROBES=" + std::to_string(probes)},
                  code.forward_frag[technique][probes]);
        }
    }
    build("shadow.vert", {"MASKED=0"}, code.shadow_vert);
    build("shadow.vert", {"MASKED=1"}, code.shadow_masked_vert);
    build("shadow_mask.frag", {}, code.shadow_mask_frag);
    build("combine.comp", {}, code.combine_comp);
    for (int shadows = 0; shadows < 3; ++shadows) {
        build("gi_direct.comp", {"SHADOWS=" + std::to_string(shadows)}, code.gi_direct_comp[shadows]);
    }
    for (int still = 0; still < 2; ++still) {
        build("gi_check.comp", {"EXTRAPOLATE=" + std::to_string(still)}, code.gi_check_comp[still]);
        build("gi_blend.comp", {"KEEP_CHANGE=" + std::to_string(still)}, code.gi_blend_comp[still]);
    }
    build("gi_relight.comp", {}, code.gi_relight_comp);
    build("gi_extrapolate.comp", {}, code.gi_extrapolate_comp);
    build("gi_surface.frag", {}, code.gi_surface_frag);
    build("gi_gather.comp", {}, code.gi_gather_comp);
    build("probe_view.vert", {}, code.probe_view_vert);
    build("probe_view.frag", {}, code.probe_view_frag);
    if (!errors.empty()) return {std::nullopt, errors};
    return {std::move(code), {}};
}

}  // namespace xilight::view
