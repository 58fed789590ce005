// The frame the renderer runs on a device is the one the GPU-free test
// declares: for each technique (and without multisampling, and with the probe
// view), the renderer's own graph, planned with the GPU-free test's memory
// sizes (so that the text does not depend on this device's), is the text
// that tests/unit/render/test_frame_plan.cpp keeps in
// tests/unit/render/frame_plans/.
#include "gpu/context.hpp"
#include "no_device.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "unit/render/frame_plans.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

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

class FramePlans : public ::testing::TestWithParam<frame_plans::Case> {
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
    static std::string plan_of(const frame_plans::Case& c) {
        const scene::Scene scene = scene::load_gltf(source / "scenes/cornell_box.gltf");
        const RenderSettings s = frame_plans::settings(c);
        const Renderer renderer(*context_, scene, s);
        const graph::Graph& frame = renderer.frame_graph().graph();
        return graph::barrier_plan_text(frame, graph::compile(frame, frame_plans::fake_device()));
    }
    static inline std::unique_ptr<gpu::Context> context_;
    static inline std::string skip_;
};

TEST_P(FramePlans, MatchTheCommittedText) {
    const frame_plans::Case& c = GetParam();
    const std::string plan = plan_of(c);
    const std::filesystem::path file = source / "tests/unit/render/frame_plans" / (std::string(c.name) + ".txt");
    EXPECT_EQ(plan, read(file)) << "the renderer's frame differs from the GPU-free declaration's (" << file.string() << ")";
}

INSTANTIATE_TEST_SUITE_P(Techniques, FramePlans, ::testing::ValuesIn(frame_plans::cases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace xilight::render
