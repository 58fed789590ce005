// shaders/variants.txt is the one list of the frame's shader modules: the
// build compiles it with glslangValidator, the viewer's hot reload with the
// glslang library. Both must give the same code, line for line.
#include "render/pipelines.hpp"
#include "spirv/variant_sources.h"
#include "view/shader_reload.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace xilight::view {
namespace {

const render::ShaderCode& built_in() { return render::ShaderCode::built_in(); }

TEST(ShaderVariants, HotReloadCompilesTheSourceTreeToTheBuiltInCodeOfEveryVariant) {
    const ShaderReload reload = ShaderReloader(XILIGHT_SOURCE_DIR "/shaders").compile_all();
    ASSERT_TRUE(reload.code) << reload.errors;
    for (std::size_t i = 0; i < shaders::variant_count; ++i) {
        EXPECT_EQ(reload.code->modules[i], built_in().modules[i]) << shaders::variant_sources[i].symbol;
    }
}

// A define that changes nothing (a misspelt TECHNIQUE_ name reads as 0) would
// make two lines compile to the same module.
TEST(ShaderVariants, EveryLineCompilesToCodeOfItsOwn) {
    std::set<std::vector<std::uint32_t>> seen;
    for (std::size_t i = 0; i < shaders::variant_count; ++i) {
        EXPECT_FALSE(built_in().modules[i].empty()) << shaders::variant_sources[i].symbol;
        EXPECT_TRUE(seen.insert(built_in().modules[i]).second)
            << shaders::variant_sources[i].symbol << " compiles to the code of an earlier line";
    }
}

TEST(ShaderVariants, AFailedCompileNamesTheSourceAndItsDefines) {
    const ShaderReload reload = ShaderReloader(XILIGHT_SOURCE_DIR "/tests/view/no_such_folder").compile_all();
    EXPECT_FALSE(reload.code);
    EXPECT_NE(reload.errors.find("forward.frag (TECHNIQUE=TECHNIQUE_SOFT) (PROBES=1):"), std::string::npos)
        << reload.errors;
}

}  // namespace
}  // namespace xilight::view
