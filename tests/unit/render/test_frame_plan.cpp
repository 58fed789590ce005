// The renderer's real frame, declared without a GPU (render/frame/frame.hpp)
// and compiled on a fake device: each technique's barrier plan text against
// the one kept in frame_plans/, and the frame's structure. A change to the
// frame shows here as a change of text; bless it with XILIGHT_BLESS=1 once
// the new plan is the intended one. tests/e2e/test_frame_plans.cpp checks
// that the renderer on a device plans the same text, and docs/rendergraph.md
// shows the thesis's frame from here.
#include "render/frame/frame.hpp"
#include "render/frame/debug_views.hpp"
#include "unit/render/frame_plans.hpp"
#include "render/gi_status.hpp"
#include "render/light_views.hpp"
#include "render/probe_volume.hpp"
#include "scene/scene.hpp"
#include "xilight/graph/debug.hpp"
#include "xilight/graph/plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace xilight::render {
namespace {

// Non-null sampler handles: a sampled use with a sampler is a combined image
// sampler, as in the renderer. Never dereferenced: nothing is recorded.
VkSampler fake_sampler(std::uintptr_t n) { return reinterpret_cast<VkSampler>(n); }

graph::ImportedBuffer fake_buffer(const char* name, VkDeviceSize size) { return {.desc = {name, size}}; }

// The Cornell box's default grid (8 x 8 x 8, 128 rays), as ProbeVolume imports it.
ProbeGiInputs fake_probes(bool progressive) {
    const std::uint32_t probes = 512, rays = 128;
    const gi::AtlasLayout atlas = gi::AtlasLayout::for_probes(probes, irradiance_interior);
    ProbeGiInputs in{.probes = probes, .rays = rays, .max_updates = 2, .atlas = {atlas.width(), atlas.height()},
                     .buffers = {.probes = fake_buffer("probe_positions", probes * 32),
                                 .hits = fake_buffer("probe_ray_hits", probes * rays * 32),
                                 .blend_terms = fake_buffer("probe_blend_terms", probes * rays * 16),
                                 .hit_weights = fake_buffer("probe_hit_weights", probes * rays * 32),
                                 .bvh_nodes = fake_buffer("probe_cell_bvh_nodes", 4096),
                                 .bvh_triangles = fake_buffer("probe_cell_bvh_triangles", 4096),
                                 .bvh_trees = fake_buffer("probe_cell_bvh_trees", 512)},
                     .report = {.desc = {"gi_report", sizeof(GiStatus)}, .final = graph::state_after(graph::Usage::host_read)}};
    if (progressive) {
        in.irradiance = graph::ImportedImage{.desc = {"probe_irradiance", probe_irradiance_format, in.atlas}};
        in.status = fake_buffer("probe_status", sizeof(GiStatus));
    }
    return in;
}

const scene::Scene& cornell_box() {
    static const scene::Scene scene = scene::load_gltf(std::string(XILIGHT_SOURCE_DIR) + "/scenes/cornell_box.gltf");
    return scene;
}

// A frame of the Cornell box as `xilight render` (readback) or the viewer
// (its own passes after, probes progressive) declares it.
struct Declared {
    RenderSettings settings;
    std::vector<LightView> lights;
    std::vector<Draw> draws;  // none: nothing is recorded
    SceneDrawing drawing{draws, nullptr};
    DeclaredFrame frame;

    explicit Declared(RenderSettings s, bool viewer = false) : settings(s) {
        std::vector<std::string> notes;
        lights = fit_light_views(cornell_box(), settings, notes);
        FrameInputs in{.settings = settings,
                       .lights = lights,
                       .vertices = fake_buffer("vertices", 1 << 16),
                       .indices = fake_buffer("indices", 1 << 14),
                       .samplers = {fake_sampler(1), fake_sampler(2)},
                       .drawing = drawing};
        if (settings.technique == Technique::seed) in.hemisphere = fake_buffer("hemisphere", settings.samples * 16);
        if (settings.indirect == Indirect::probes) in.probes = fake_probes(settings.probes.progressive);
        if (viewer) {
            in.consume = [](graph::Graph& g, graph::ImageHandle radiance) {
                graph::ImageHandle target = g.import_image(
                    {.desc = {"swapchain", VK_FORMAT_B8G8R8A8_UNORM, {64, 64}},
                     .final = graph::state_after(graph::Usage::present)});
                g.add_pass("present", graph::PassKind::graphics, [&](graph::PassBuilder& b) {
                    b.read(radiance, graph::Usage::sampled_fragment);
                    target = b.color_attachment(target);
                }, [](const graph::PassContext&) {});
            };
        } else {
            in.readback = graph::ImportedBuffer{.desc = {"readback", VkDeviceSize{16} * s.size.x * s.size.y},
                                                .final = graph::state_after(graph::Usage::host_read)};
        }
        frame = declare_frame(in);
    }

    std::vector<std::string> pass_names() const {
        std::vector<std::string> names;
        for (const graph::PassDecl& p : frame.graph.passes()) names.push_back(p.name);
        return names;
    }
};

// A case's frame with other settings (frame_plans.hpp).
RenderSettings with(Technique technique, Indirect indirect = Indirect::probes) {
    return frame_plans::settings({"", technique, indirect});
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The plan text against frame_plans/NAME.txt, or written there with XILIGHT_BLESS=1.
void expect_plan(const Declared& d, const std::string& name) {
    const std::string text = graph::barrier_plan_text(d.frame.graph, graph::compile(d.frame.graph, frame_plans::fake_device()));
    const std::string path = std::string(XILIGHT_SOURCE_DIR) + "/tests/unit/render/frame_plans/" + name + ".txt";
    const char* bless = std::getenv("XILIGHT_BLESS");
    if (bless && std::string(bless) == "1") {
        std::ofstream(path) << text;
        return;
    }
    EXPECT_EQ(text, read_file(path)) << "the frame's plan differs from " << path
                                     << "; if the new plan is meant, bless it: XILIGHT_BLESS=1 ctest -R FramePlan";
}

class FramePlan : public ::testing::TestWithParam<frame_plans::Case> {};

TEST_P(FramePlan, MatchesTheCommittedText) {
    expect_plan(Declared(frame_plans::settings(GetParam())), GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Techniques, FramePlan, ::testing::ValuesIn(frame_plans::cases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(FramePlanViewer, TheViewersFrameMatchesItsPlanText) {
    RenderSettings s = with(Technique::soft);
    s.probes.progressive = true;
    s.show = {"probes"};
    expect_plan(Declared(s, true), "soft_viewer_probe_view");
}

// docs/rendergraph.md's frame example is the thesis's frame, verbatim.
TEST(FramePlanDocs, TheDocsShowTheRealFrame) {
    const std::string doc = read_file(std::string(XILIGHT_SOURCE_DIR) + "/docs/rendergraph.md");
    const std::string plan = read_file(std::string(XILIGHT_SOURCE_DIR) + "/tests/unit/render/frame_plans/hard_constant.txt");
    ASSERT_FALSE(plan.empty());
    EXPECT_NE(doc.find("```\n" + plan + "```\n"), std::string::npos)
        << "docs/rendergraph.md must show tests/unit/render/frame_plans/hard_constant.txt as a code block";
}

TEST(FrameDeclaration, EveryFrameIsValidAndEndsInItsOutput) {
    for (const TechniqueName& technique : technique_names()) {
        for (const IndirectName& indirect : indirect_names()) {
            const Technique t = technique.technique;
            const Indirect i = indirect.indirect;
            SCOPED_TRACE(std::string(technique_name(t)) + " " + std::string(indirect_name(i)));
            const Declared d(with(t, i));
            EXPECT_EQ(graph::validate(d.frame.graph), std::vector<std::string>{});
            EXPECT_EQ(d.pass_names().back(), "readback");
            EXPECT_EQ(d.frame.features.probes != nullptr, i == Indirect::probes);
        }
    }
}

TEST(FrameDeclaration, PhongDeclaresNoShadowPassesAndTheThesisTechniquesTwoPerLayer) {
    auto count = [](const Declared& d, const std::string& prefix) {
        std::size_t n = 0;
        for (const std::string& name : d.pass_names()) n += name.rfind(prefix, 0) == 0;
        return n;
    };
    const Declared phong(with(Technique::phong, Indirect::constant));
    EXPECT_EQ(count(phong, "shadow_"), 0u);
    EXPECT_EQ(count(phong, "combine"), 0u);
    const Declared hard(with(Technique::hard, Indirect::constant));
    std::uint32_t layers = 0;
    for (const LightView& v : hard.lights) layers += v.layers();
    EXPECT_GT(layers, 0u);
    EXPECT_EQ(count(hard, "shadow_back_faces_culled"), layers);
    EXPECT_EQ(count(hard, "shadow_front_faces_culled"), layers);
    EXPECT_EQ(count(hard, "combine"), 1u);
}

TEST(FrameDeclaration, EveryPassBelongsToTheFeatureThatAddedIt) {
    const Declared d(with(Technique::hard));
    const FrameFeatures& f = d.frame.features;
    ASSERT_NE(f.probes, nullptr);
    std::vector<std::string> features;
    for (const auto& feature : f.list) features.push_back(feature->name());
    EXPECT_EQ(features, (std::vector<std::string>{"shadow_maps", "probe_gi", "forward_shading", "readback"}));
    std::vector<std::string> probe_passes;
    for (std::uint32_t p = 0; p < d.frame.graph.passes().size(); ++p) {
        if (f.list[f.feature_of(p)].get() == f.probes) probe_passes.push_back(d.frame.graph.passes()[p].name);
    }
    // A still frame: clear, direct light, two updates of three passes, extrapolation, report, then the gather.
    EXPECT_EQ(probe_passes, (std::vector<std::string>{"gi_clear", "gi_direct", "gi_check_1", "gi_relight_1", "gi_blend_1",
                                                       "gi_check_2", "gi_relight_2", "gi_blend_2", "gi_extrapolate",
                                                       "gi_report", "gi_surface", "gi_gather"}));
    EXPECT_EQ(d.frame.graph.passes()[f.first_pass[2]].name, "forward");
    EXPECT_EQ(f.feature_of(std::uint32_t(d.frame.graph.passes().size() - 1)), 3u);
}

TEST(FrameDeclaration, AFrameWithoutAnOutputIsRefused) {
    RenderSettings s = with(Technique::hard, Indirect::constant);
    std::vector<std::string> notes;
    const std::vector<LightView> lights = fit_light_views(cornell_box(), s, notes);
    const std::vector<Draw> draws;
    const SceneDrawing drawing(draws, nullptr);
    const FrameInputs in{.settings = s, .lights = lights, .samplers = {fake_sampler(1), fake_sampler(2)},
                         .drawing = drawing};
    EXPECT_THROW(declare_frame(in), std::logic_error);
}

// The debug views' table (frame/debug_views.hpp): each view alone and all of
// them, with and without multisampling, make valid frames whose last view
// leaves a resolved image; a view that needs probes is left out without them.
TEST(DebugViews, EachViewAndAllTogetherMakeValidFramesThatEndResolved) {
    std::vector<std::string> all;
    for (const DebugView& view : debug_views()) {
        EXPECT_NE(std::string(view.name), "");
        EXPECT_NE(std::string(view.help), "");
        EXPECT_EQ(find_debug_view(view.name), &view);
        all.push_back(view.name);
    }
    std::vector<std::vector<std::string>> choices{all};
    for (const std::string& name : all) choices.push_back({name});
    for (const std::vector<std::string>& show : choices) {
        for (const std::uint32_t msaa : {1u, 4u}) {
            for (const Indirect indirect : {Indirect::probes, Indirect::constant}) {
                SCOPED_TRACE(show_text(show) + " " + std::to_string(msaa) + "x " + std::string(indirect_name(indirect)));
                RenderSettings s = with(Technique::hard, indirect);
                s.msaa = msaa;
                s.show = show;
                const Declared d(s);
                EXPECT_EQ(graph::validate(d.frame.graph), std::vector<std::string>{});
                EXPECT_NO_THROW(graph::compile(d.frame.graph, frame_plans::fake_device()));
                // shadow_maps, probe_gi with probes, forward_shading, the views drawn, readback.
                const std::size_t views = views_drawn(show, indirect == Indirect::probes).size();
                EXPECT_EQ(d.frame.features.list.size(), 3 + views + (indirect == Indirect::probes));
                if (indirect == Indirect::constant) {
                    for (const DebugView* view : views_drawn(show, false)) EXPECT_FALSE(view->needs_probes);
                }
            }
        }
    }
}

TEST(DebugViews, AnUnknownNameIsRefusedWithTheNamesThereAre) {
    EXPECT_EQ(show_problem({}), std::nullopt);
    const std::optional<std::string> problem = show_problem({"probes", "normals"});
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("'normals'"), std::string::npos) << *problem;
    EXPECT_NE(problem->find("probes"), std::string::npos) << *problem;
    EXPECT_EQ(show_text({"probes", "probes"}), "probes");
}

struct Marker {
    static constexpr const char* blackboard_name = "marker";
    int value = 0;
};

TEST(FrameBlackboard, AMissingEntryNamesItsReaderAndALaterPutReplacesIt) {
    FrameBlackboard board;
    EXPECT_EQ(board.find<Marker>(), nullptr);
    try {
        board.get<Marker>("the test");
        FAIL() << "no throw";
    } catch (const std::logic_error& e) {
        EXPECT_EQ(std::string(e.what()), "the test needs the frame's marker, which no feature before it put on the blackboard");
    }
    board.put(Marker{1});
    board.put(Marker{2});
    EXPECT_EQ(board.get<Marker>("the test").value, 2);
}

}  // namespace
}  // namespace xilight::render
