// The viewer's pieces that need no window or GPU: the script format, the
// settings keys, the camera control and the `render` command line.
#include "render/camera_pose.hpp"
#include "view/camera_control.hpp"
#include "view/controls.hpp"
#include "view/render_command_line.hpp"
#include "view/script.hpp"
#include "view/window_capture.hpp"
#include "image/image_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace xilight::view {
namespace {

using Kind = ScriptEvent::Kind;

TEST(Script, ParsesEveryEventAndSortsByFrameKeepingFileOrder) {
    const auto events = parse_script("# a comment\n"
                                     "5 key T\n"
                                     "\n"
                                     "  2 orbit 30 -10.5\n"
                                     "5 resize 320 200\n"
                                     "3 zoom -2\n"
                                     "4 screenshot out/a.png\n"
                                     "4 capture out/w.png\n"
                                     "6 append forward.frag  #error not GLSL # still text\n"
                                     "7 time 1.25\n",
                                     "s.txt");
    ASSERT_EQ(events.size(), 8u);
    EXPECT_EQ(events[0].kind, Kind::orbit);
    EXPECT_EQ(events[0].amount, glm::vec2(30.0f, -10.5f));
    EXPECT_EQ(events[0].line, 4);
    EXPECT_EQ(events[1].kind, Kind::zoom);
    EXPECT_EQ(events[1].amount.x, -2.0f);
    EXPECT_EQ(events[2].kind, Kind::screenshot);
    EXPECT_EQ(events[2].name, "out/a.png");
    EXPECT_EQ(events[3].kind, Kind::capture);
    EXPECT_EQ(events[3].name, "out/w.png");
    EXPECT_EQ(events[4].kind, Kind::key);  // frame 5, first in the file
    EXPECT_EQ(events[4].name, "T");
    EXPECT_EQ(events[5].kind, Kind::resize);
    EXPECT_EQ(events[5].amount, glm::vec2(320.0f, 200.0f));
    EXPECT_EQ(events[6].kind, Kind::append);
    EXPECT_EQ(events[6].name, "forward.frag");
    EXPECT_EQ(events[6].text, "#error not GLSL # still text");
    EXPECT_EQ(events[7].kind, Kind::time);
    EXPECT_EQ(events[7].seconds, 1.25);
}

TEST(Script, ErrorsNameTheSourceAndLine) {
    auto message = [](const char* text) {
        try {
            parse_script(text, "s.txt");
        } catch (const ScriptError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("1 key T\nx key T\n"), "s.txt:2: expected a frame number first, got 'x'");
    EXPECT_EQ(message("1 key NOPE\n"), "s.txt:1: no key is named 'NOPE'");
    EXPECT_EQ(message("1 orbit 3\n"), "s.txt:1: 'orbit' takes 2 arguments, got 1");
    EXPECT_EQ(message("1 zoom far\n"), "s.txt:1: expected a number, got 'far'");
    EXPECT_EQ(message("1 resize 0 10\n"), "s.txt:1: resize takes a width and a height in whole pixels, at least 1");
    EXPECT_EQ(message("1 append forward.frag\n"), "s.txt:1: 'append' takes a file and the text of a line");
    EXPECT_EQ(message("1 time soon\n"), "s.txt:1: 'time' takes the seconds to pose the animation at, a number >= 0; got 'soon'");
    EXPECT_EQ(message("1 time nan\n"), "s.txt:1: 'time' takes the seconds to pose the animation at, a number >= 0; got 'nan'");
    EXPECT_EQ(message("1 time 1 2\n"), "s.txt:1: 'time' takes 1 arguments, got 2");
    EXPECT_NE(message("1 fly 1 2\n").find("unknown event 'fly'"), std::string::npos);
}

TEST(Controls, EveryKeyNameMapsToItsBinding) {
    for (const KeyBinding& b : key_bindings()) {
        EXPECT_EQ(action_for_key(b.name), b.action) << b.name;
        EXPECT_EQ(action_for_glfw_key(b.glfw_key), b.action) << b.name;
    }
    EXPECT_FALSE(action_for_key("w"));  // names are upper case, as GLFW's
}

TEST(Controls, SettingsActionsStayInRange) {
    render::RenderSettings s;
    s.technique = render::Technique::soft;
    s.samples = 4096;
    s.shadow_map = 32;
    s = adjusted(s, Action::next_technique, 1.0f, glm::vec3(1.0f), 8192);
    EXPECT_EQ(s.technique, render::Technique::phong);
    EXPECT_EQ(adjusted(s, Action::more_samples, 1.0f, glm::vec3(1.0f), 8192).samples, 4096u);
    s.samples = 1;
    EXPECT_EQ(adjusted(s, Action::fewer_samples, 1.0f, glm::vec3(1.0f), 8192).samples, 1u);
    EXPECT_EQ(adjusted(s, Action::smaller_shadow_map, 1.0f, glm::vec3(1.0f), 8192).shadow_map, 16u);
    s.shadow_map = 8192;
    EXPECT_EQ(adjusted(s, Action::larger_shadow_map, 1.0f, glm::vec3(1.0f), 8192).shadow_map, 8192u);
    EXPECT_EQ(*adjusted(s, Action::larger_radius, 8.0f, glm::vec3(1.0f), 8192).radius, 10.0f);
    EXPECT_EQ(*adjusted(s, Action::less_ambient, 1.0f, glm::vec3(5.0f), 8192).ambient, glm::vec3(4.0f));
    EXPECT_FALSE(adjusted(s, Action::fly_forward, 1.0f, glm::vec3(1.0f), 8192).radius);
}

TEST(Controls, DocsViewerListsEveryKey) {
    std::ifstream in(XILIGHT_SOURCE_DIR "/docs/viewer.md");
    ASSERT_TRUE(in) << "docs/viewer.md is missing";
    std::ostringstream doc;
    doc << in.rdbuf();
    for (const KeyBinding& b : key_bindings()) {
        EXPECT_NE(doc.str().find("`" + std::string(b.name) + "`"), std::string::npos) << b.name << ": " << b.what;
    }
}

scene::Scene box_scene() {
    scene::Scene s;
    s.bounds = {glm::vec3(-1.0f), glm::vec3(1.0f)};
    s.camera.position = {0.0f, 0.0f, 5.0f};
    s.camera.forward = {0.0f, 0.0f, -1.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    return s;
}

TEST(CameraControl, UntouchedAndResetMeanTheScenesCamera) {
    CameraControl control(box_scene(), std::nullopt);
    EXPECT_FALSE(control.pose());
    control.orbit(10.0f, 0.0f);
    ASSERT_TRUE(control.pose());
    control.reset();
    EXPECT_FALSE(control.pose());
}

TEST(CameraControl, OrbitsAboutTheSceneCentreAndZoomsByTenPercentAStep) {
    CameraControl control(box_scene(), std::nullopt);
    control.orbit(90.0f, 0.0f);
    const render::CameraPose quarter = *control.pose();
    EXPECT_NEAR(glm::distance(quarter.target, glm::vec3(0.0f)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(quarter.position, glm::vec3(0.0f)), 5.0f, 1e-4f);
    EXPECT_NEAR(quarter.position.z, 0.0f, 1e-4f);
    control.zoom(2.0f);
    EXPECT_NEAR(glm::length(control.pose()->position), 5.0f * 0.81f, 1e-4f);
    control.orbit(0.0f, 500.0f);  // stops short of the pole
    EXPECT_LT(control.pose()->position.y / glm::length(control.pose()->position), 1.0f);
}

TEST(CameraControl, ZoomingAnOrthographicViewNarrowsIt) {
    scene::Scene scene = box_scene();
    scene.camera.ymag = 2.0f;
    CameraControl control(scene, std::nullopt);
    control.zoom(2.0f);
    ASSERT_TRUE(control.pose());
    EXPECT_NEAR(control.pose()->ymag, 2.0f * 0.81f, 1e-5f);
    EXPECT_NEAR(control.pose()->position.z, 5.0f, 1e-5f);  // where it was: nearer would show the same
}

TEST(CameraControl, FlyMovesCameraAndTargetTogether) {
    CameraControl control(box_scene(), std::nullopt);
    control.fly({0.0f, 0.0f, 1.0f});
    const float step = 0.05f * glm::length(glm::vec3(2.0f));
    EXPECT_NEAR(control.pose()->position.z, 5.0f - step, 1e-5f);
    EXPECT_NEAR(control.pose()->target.z, -step, 1e-5f);
}

TEST(RenderCommandLine, FloatsReadBackExactly) {
    for (float v : {0.1f, 1.0f / 3.0f, 708.5954f, -466.21307f, 1e-8f, 3.4e38f, 39.307648f, 0.0f}) {
        EXPECT_EQ(std::strtof(exact(v).c_str(), nullptr), v) << exact(v);
    }
    EXPECT_EQ(exact(0.5f), "0.5");
}

TEST(RenderCommandLine, QuotesForTheShellAndNamesEverySettingTheFrameReads) {
    EXPECT_EQ(shell_quote("/a/b.gltf"), "/a/b.gltf");
    EXPECT_EQ(shell_quote("my box's.gltf"), "'my box'\\''s.gltf'");
    render::RenderSettings s;
    s.size = {320, 200};
    const std::string plain = render_command_line("/opt/x light/bin/xilight", "/s.gltf", "/o.png", s);
    EXPECT_EQ(plain, "'/opt/x light/bin/xilight' render /s.gltf -o /o.png --technique=soft --indirect=probes "
                     "--size=320x200 --samples=36 --shadow-map=2048 --light-samples=16 --pcf-size=3 --msaa=4 "
                     "--probe-rays=128 --gi-tolerance=0.02 --sky=0,0,0 --tonemap=none");
    // Without probes, none of their settings.
    render::RenderSettings constant = s;
    constant.indirect = render::Indirect::constant;
    const std::string constant_line = render_command_line("/x", "/s.gltf", "/o.png", constant);
    EXPECT_EQ(constant_line.find("--probe"), std::string::npos) << constant_line;
    EXPECT_EQ(constant_line.find("--gi-"), std::string::npos) << constant_line;
    // The display is spelled out: its default depends on the scene.
    const image::Display bright{.exposure = 1.5f, .curve = image::ToneCurve::khr_neutral};
    EXPECT_NE(render_command_line("/x", "/s.gltf", "/o.png", s, bright).find(" --exposure=1.5 --tonemap=khr-neutral"),
              std::string::npos);
    render::RenderSettings tuned = s;
    tuned.technique = render::Technique::pcss;
    tuned.light_samples = 36;
    EXPECT_NE(render_command_line("/x", "/s.gltf", "/o.png", tuned).find(" --technique=pcss "), std::string::npos);
    EXPECT_NE(render_command_line("/x", "/s.gltf", "/o.png", tuned).find(" --light-samples=36 "), std::string::npos);
    render::RenderSettings aliased = s;
    aliased.msaa = 1;
    EXPECT_NE(render_command_line("/x", "/s.gltf", "/o.png", aliased).find(" --msaa=1 "), std::string::npos);
    render::RenderSettings gi = s;
    gi.sky = glm::vec3(0.5f, 0.75f, 1.0f);
    gi.probes.budget = 64;
    gi.probes.rays = 256;
    const std::string gi_line = render_command_line("/x", "/s.gltf", "/o.png", gi);
    EXPECT_NE(gi_line.find(" --probes=64 --probe-rays=256 "), std::string::npos) << gi_line;
    EXPECT_NE(gi_line.find(" --sky=0.5,0.75,1 "), std::string::npos) << gi_line;
    EXPECT_EQ(gi_line.find(" --show"), std::string::npos) << "no debug view: no --show";
    gi.show = {"probes", "probes"};
    EXPECT_NE(render_command_line("/x", "/s.gltf", "/o.png", gi).find(" --show=probes "), std::string::npos);
    s.camera = render::CameraPose{{1.0f, -2.0f, 3.0f}, {0.0f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 40.0f};
    s.light_position = glm::vec3(-1.5f, 2.0f, 0.25f);
    s.radius = 28.5f;
    const std::string moved = render_command_line("/bin/xilight", "/s.gltf", "/o.png", s);
    EXPECT_NE(moved.find(" --radius=28.5 "), std::string::npos) << moved;
    EXPECT_NE(moved.find(" --camera-position=1,-2,3 --camera-target=0,0.5,0 --camera-up=0,1,0 --fov=40"),
              std::string::npos) << moved;
    EXPECT_NE(moved.find(" --light-position=-1.5,2,0.25"), std::string::npos) << moved;
    // A scene far from its file's origin: the settings are in render space,
    // the line in the file's coordinates, every digit kept.
    const glm::dvec3 origin(1048576.0, 0.0, -3145728.0);
    const std::string far = render_command_line("/bin/xilight", "/s.gltf", "/o.png", s, {}, origin);
    EXPECT_NE(far.find(" --camera-position=1048577,-2,-3145725 --camera-target=1048576,0.5,-3145728 --camera-up=0,1,0"),
              std::string::npos) << far;
    EXPECT_NE(far.find(" --light-position=1048574.5,2,-3145727.75"), std::string::npos) << far;
    // A posed scene names its animation by index, with the time.
    const std::string posed = render_command_line("/bin/xilight", "/s.gltf", "/o.png", s, {}, glm::dvec3(0.0),
                                                  scene::Pose{.animation = 2, .seconds = 1.25});
    EXPECT_NE(posed.find(" --animation=2 --time=1.25 "), std::string::npos) << posed;
    // An orthographic view gives its height instead of a field of view.
    s.camera->ymag = 1.5f;
    const std::string flat = render_command_line("/bin/xilight", "/s.gltf", "/o.png", s);
    EXPECT_NE(flat.find(" --camera-up=0,1,0 --orthographic=1.5"), std::string::npos) << flat;
    EXPECT_EQ(flat.find("--fov"), std::string::npos) << flat;
    EXPECT_EQ(moved.find("--time"), std::string::npos) << moved;
}

TEST(RenderCommandLine, DoublesReadBackExactly) {
    for (double v : {0.1, 1048577.25, -3145727.75, 9560000512.0, 1e-300, 0.0}) {
        EXPECT_EQ(std::strtod(exact(v).c_str(), nullptr), v) << exact(v);
    }
    EXPECT_EQ(exact(1048577.25), "1048577.25");
}

TEST(RenderCommandLine, WorldCoordinatesReadBackAsTheRenderSpaceFloat) {
    for (double origin : {0.0, 1024.0, -3145728.0, 1073741824.0, 9560000512.0}) {
        for (float v : {0.1f, 741.25531f, -381.99713f, 1e-3f, 0.0f}) {
            // Exact within 2^29 times the value's size of the origin (scene/render_space.hpp).
            if (std::abs(origin) > std::ldexp(std::abs(double(v)), 29) && v != 0.0f) continue;
            const std::string text = exact_world(v, origin);
            EXPECT_EQ(float(std::strtod(text.c_str(), nullptr) - origin), v) << text << " " << origin;
        }
    }
    EXPECT_EQ(exact_world(741.25531f, 0.0), exact(741.25531f));  // as short as exact(float) where the origin is 0
}

TEST(RenderCommandLine, NamesTheRunningBinaryByItsAbsolutePath) {
    const std::filesystem::path binary = running_binary();
    EXPECT_TRUE(binary.is_absolute()) << binary;
    EXPECT_TRUE(std::filesystem::equivalent(binary, "/proc/self/exe")) << binary;
}

TEST(WindowCapture, DecodedCodesEncodeBackToThemselves) {
    for (int code = 0; code < 256; ++code) {
        const float linear = image::srgb_decode(std::uint8_t(code));
        EXPECT_EQ(std::lround(image::srgb_encode(linear) * 255.0f), code);
    }
}

TEST(CameraPose, TheSceneCameraThroughAPoseKeepsItsView) {
    const scene::Scene s = box_scene();
    const scene::Camera c = render::camera_for(s, render::pose_of(s.camera));
    EXPECT_EQ(c.position, s.camera.position);
    EXPECT_NEAR(glm::distance(c.forward, s.camera.forward), 0.0f, 1e-6f);
    EXPECT_NEAR(c.yfov, s.camera.yfov, 1e-6f);
    EXPECT_GE(c.zfar, s.camera.zfar);
}

}  // namespace
}  // namespace xilight::view
