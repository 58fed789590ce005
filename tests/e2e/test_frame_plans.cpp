// The real frame's barrier plan, as engine/render/frame_graph.cpp builds it
// for each technique (and without multisampling, and with the probe view),
// against the text committed in tests/e2e/frame_plans/ (XILIGHT_BLESS=1
// writes them anew: review the diff). docs/rendergraph.md
// shows the thesis's frame, and must show it as it is.
#include "gpu/context.hpp"
#include "no_device.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace xilight::render {
namespace {

const std::filesystem::path source = XILIGHT_SOURCE_DIR;

std::string read(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

struct Case {
    const char* name;
    Technique technique;
    Indirect indirect;
    std::uint32_t msaa = RenderSettings{}.msaa;
    bool show_probes = false;
};

class FramePlans : public ::testing::TestWithParam<Case> {
protected:
    static void SetUpTestSuite() {
        try {
            context_ = std::make_unique<gpu::Context>(gpu::ContextOptions{.validation = true});
        } catch (const std::exception& e) {
            skip_ = e.what();
        }
    }
    static void TearDownTestSuite() { context_.reset(); }
    void SetUp() override {
        if (!context_) XILIGHT_NO_DEVICE(skip_);
    }
    static std::string plan_of(const Case& c) {
        const scene::Scene scene = scene::load_gltf(source / "scenes/cornell_box.gltf");
        RenderSettings s;
        s.technique = c.technique;
        s.indirect = c.indirect;
        s.size = {64, 64};
        s.shadow_map = 256;
        s.probes.max_updates = 2;  // the loop's shape, twice
        s.msaa = c.msaa;
        s.show_probes = c.show_probes;
        const Renderer renderer(*context_, scene, s);
        return graph::barrier_plan_text(renderer.frame_graph().graph(), renderer.frame_graph().plan());
    }
    static inline std::unique_ptr<gpu::Context> context_;
    static inline std::string skip_;
};

TEST_P(FramePlans, MatchTheCommittedText) {
    const Case& c = GetParam();
    const std::string plan = plan_of(c);
    const std::filesystem::path file = source / "tests/e2e/frame_plans" / (std::string(c.name) + ".txt");
    if (std::getenv("XILIGHT_BLESS")) std::ofstream(file) << plan;
    EXPECT_EQ(plan, read(file)) << "the frame's plan changed: review it, then bless with XILIGHT_BLESS=1";
}

INSTANTIATE_TEST_SUITE_P(Techniques, FramePlans,
                         ::testing::Values(Case{"phong_constant", Technique::phong, Indirect::constant},
                                           Case{"hard_constant", Technique::hard, Indirect::constant},
                                           Case{"seed_constant", Technique::seed, Indirect::constant},
                                           Case{"hard_probes", Technique::hard, Indirect::probes},
                                           // Without multisampling: no resolve, no multisampled image.
                                           Case{"hard_constant_msaa1", Technique::hard, Indirect::constant, 1},
                                           // The probe view draws into the multisampled images and resolves them.
                                           Case{"hard_probes_shown", Technique::hard, Indirect::probes,
                                                RenderSettings{}.msaa, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// docs/rendergraph.md's frame example is the thesis's frame, verbatim.
TEST(FramePlanDocs, TheDocsShowTheRealFrame) {
    const std::string doc = read(source / "docs/rendergraph.md");
    const std::string plan = read(source / "tests/e2e/frame_plans/hard_constant.txt");
    ASSERT_FALSE(plan.empty());
    EXPECT_NE(doc.find("```\n" + plan + "```\n"), std::string::npos)
        << "docs/rendergraph.md must show tests/e2e/frame_plans/hard_constant.txt as a code block";
}

}  // namespace
}  // namespace xilight::render
