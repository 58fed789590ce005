#include "view/glsl_compiler.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <fstream>
#include <memory>
#include <sstream>

namespace xilight::view {
namespace {

std::string read_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Resolves #include "name" against the including file's folder.
class FolderIncluder : public glslang::TShader::Includer {
public:
    explicit FolderIncluder(std::filesystem::path folder) : folder_(std::move(folder)) {}

    IncludeResult* includeLocal(const char* name, const char*, size_t) override {
        const std::filesystem::path path = folder_ / name;
        std::ifstream in(path, std::ios::binary);
        if (!in) return nullptr;  // glslang reports the missing file
        auto* text = new std::string(read_file(path));
        return new IncludeResult(path.string(), text->data(), text->size(), text);
    }

    void releaseInclude(IncludeResult* result) override {
        if (!result) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    std::filesystem::path folder_;
};

EShLanguage stage_of(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext == ".vert") return EShLangVertex;
    if (ext == ".frag") return EShLangFragment;
    return EShLangCompute;
}

}  // namespace

GlslCompiler::GlslCompiler() { glslang::InitializeProcess(); }
GlslCompiler::~GlslCompiler() { glslang::FinalizeProcess(); }

CompiledShader GlslCompiler::compile(const std::filesystem::path& file, const std::vector<std::string>& defines) const {
    CompiledShader result;
    const std::string source = read_file(file);
    if (source.empty()) {
        result.log = file.string() + ": cannot read the file";
        return result;
    }
    std::string preamble;
    for (std::string define : defines) {
        if (const std::size_t eq = define.find('='); eq != std::string::npos) define[eq] = ' ';
        preamble += "#define " + define + "\n";
    }
    const EShLanguage stage = stage_of(file);
    glslang::TShader shader(stage);
    const std::string name = file.string();
    const char* text = source.c_str();
    const char* names = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, nullptr, &names, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    FolderIncluder includer(file.parent_path());
    if (!shader.parse(GetDefaultResources(), 100, false, messages, includer)) {
        result.log = shader.getInfoLog();
        return result;
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        result.log = program.getInfoLog();
        return result;
    }
    glslang::SpvOptions options;
    spv::SpvBuildLogger logger;
    glslang::GlslangToSpv(*program.getIntermediate(stage), result.spirv, &logger, &options);
    result.log = shader.getInfoLog() + logger.getAllMessages();
    return result;
}

}  // namespace xilight::view
