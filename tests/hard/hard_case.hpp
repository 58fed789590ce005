// What the hard-case tests share: a scene rendered in-process on the Vulkan
// device (validation layers on), the CPU ground truth of where its shadows
// are, and the checks every hard case must pass.
//
// Images are rendered with zero ambient light unless a test says otherwise:
// then `hard` is exactly 0 (plus emission) in shadow and exactly `phong` where
// lit, so every pixel's shadow-test result can be read off the two images,
// and `seed / phong` is ξ itself.
#pragma once

#include "gpu/context.hpp"
#include "no_device.hpp"
#include "render/light_view.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace xilight::hard {

// Small images keep the suite fast; every property holds at any size.
inline constexpr glm::uvec2 image_size{128, 128};

// Shadow edges are blurred by the shadow map's texels; pixels this many
// texels (in the light's image plane) from an edge are not judged.
inline constexpr float edge_band_texels = 2.0f;

// The Vulkan device all tests share, with validation; null when there is none.
gpu::Context* device();
const std::string& no_device_reason();

// "1.50", or "over 16" for an edge farther than the probes reach.
std::string texels(float distance);

// printf-style formatting of one number, e.g. number("%.3g", x).
std::string number(const char* format, double value);

// A scene of the source tree, e.g. "scenes/hard/grazing_85.gltf".
scene::Scene load_scene(const std::string& relative_path);

// A camera at `eye` looking at `target` (y up, 40 degree field of view,
// planes 0.01 and 50): the close-ups of shadow edges at contact lines.
scene::Camera close_up_camera(glm::vec3 eye, glm::vec3 target);

// Whether one of the loader's warnings contains `text`.
bool has_warning(const scene::Scene& scene, const std::string& text);

// Renders once; fails the test if the validation layers report anything.
render::FrameResult render_checked(const scene::Scene& scene, const render::RenderSettings& settings);

glm::vec3 rgb(const render::FrameResult& frame, std::size_t pixel);

// NaN, infinite or negative values in any channel.
std::size_t bad_values(const render::FrameResult& frame);

enum class PixelKind {
    background,       // the camera ray misses the scene
    silhouette,       // the pixel's corners see different primitives: not judged
    no_direct_light,  // faces away from the light (phong shows no direct light)
    receiver,         // receives direct light unless something occludes it
};

struct PixelTruth {
    PixelKind kind = PixelKind::background;
    std::size_t primitive = 0;     // index into Scene::primitives
    glm::vec3 position{0.0f};      // where the camera ray meets the scene
    bool lit = false;              // the light's position is visible from `position`
    // How far, in shadow-map texels across the light's view, the nearest
    // point with the other visibility lies (infinity beyond 16 texels).
    float edge_texels = std::numeric_limits<float>::infinity();
};

// Selects the pixels of one primitive (the scene generator's mesh order).
std::function<bool(const PixelTruth&)> on_primitive(std::size_t primitive);

// Receiver pixels more than `band` texels from a shadow edge, and the shadow
// test's mistakes among them.
struct ShadowErrors {
    std::size_t lit = 0, shadowed = 0;
    std::size_t acne = 0;   // lit, rendered in shadow
    std::size_t leaks = 0;  // in shadow, rendered lit
    // Every wrongly shadowed (acne) or wrongly lit (leak, peter-panning gap)
    // receiver pixel, whatever the band, lies this close to a shadow edge.
    float worst_acne_texels = 0.0f;
    float worst_leak_texels = 0.0f;
    std::string describe(float band) const;
};

class HardCase {
public:
    HardCase(std::string name, scene::Scene scene, std::uint32_t shadow_map = 1024);

    scene::Scene& scene() { return scene_; }
    render::RenderSettings settings(render::Technique technique) const;  // without multisampling (--msaa 1)

    // Zero ambient, the case's shadow map; seed uses the default N and r.
    const render::FrameResult& phong();
    const render::FrameResult& hard();
    const render::FrameResult& seed();
    const render::FrameResult& seed_without_radius();  // seed with r = 0
    const render::FrameResult& soft();

    render::LightView light_view() const;
    const std::vector<PixelTruth>& truth();

    // Receiver pixels for which `include` holds (all when empty), judged at `band`.
    ShadowErrors shadow_errors(float band = edge_band_texels,
                               const std::function<bool(const PixelTruth&)>& include = {});

    // Every hard case: no NaN or Inf pixel, ξ within [0, 1], and seed with
    // r = 0 equal to hard away from shadow edges. Prints the margins.
    void expect_common_properties();

    // "[name] " + text, printed so ctest --verbose shows the margins.
    void report(const std::string& text) const;

private:
    bool rendered_in_shadow(std::size_t pixel);
    const render::FrameResult& cached(const std::string& key, render::RenderSettings settings);

    std::string name_;
    scene::Scene scene_;
    std::uint32_t shadow_map_;
    std::map<std::string, render::FrameResult> frames_;
    std::optional<std::vector<PixelTruth>> truth_;
};

// A test that skips itself without a Vulkan device.
class HardCaseTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!device()) XILIGHT_NO_DEVICE(no_device_reason());
    }
};

}  // namespace xilight::hard
