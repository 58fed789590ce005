// GLSL to SPIR-V at run time with the glslang library, with the options the
// build's glslangValidator uses (-V --target-env vulkan1.3): Vulkan 1.3,
// SPIR-V 1.6, #include through GL_GOOGLE_include_directive from the
// shader's folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace xilight::view {

struct CompiledShader {
    std::vector<std::uint32_t> spirv;  // empty on failure
    std::string log;                   // the compiler's errors (and warnings)
    bool ok() const { return !spirv.empty(); }
};

class GlslCompiler {
public:
    GlslCompiler();  // glslang's process-wide set-up
    ~GlslCompiler();
    GlslCompiler(const GlslCompiler&) = delete;
    GlslCompiler& operator=(const GlslCompiler&) = delete;

    // The stage comes from the extension (.vert, .frag, .comp). `defines` are
    // "NAME=VALUE" pairs, as -D gives them to glslangValidator.
    CompiledShader compile(const std::filesystem::path& file, const std::vector<std::string>& defines) const;
};

}  // namespace xilight::view
