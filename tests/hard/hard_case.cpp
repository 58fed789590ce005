#include "hard_case.hpp"

#include "ground_truth.hpp"
#include "render/light_views.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace xilight::hard {
namespace {

struct SharedDevice {
    std::unique_ptr<gpu::Context> context;
    std::string reason;
    SharedDevice() {
        try {
            context = std::make_unique<gpu::Context>(gpu::ContextOptions{.validation = true});
        } catch (const std::exception& e) {
            reason = e.what();
        }
    }
};

SharedDevice& shared_device() {
    static SharedDevice shared;
    return shared;
}

std::string percent(std::size_t part, std::size_t whole) {
    return number("%.3f%%", whole ? 100.0 * double(part) / double(whole) : 0.0);
}

}  // namespace

std::string number(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

std::string texels(float distance) { return std::isinf(distance) ? std::string("over 16") : number("%.2f", distance); }

std::function<bool(const PixelTruth&)> on_primitive(std::size_t primitive) {
    return [primitive](const PixelTruth& pixel) { return pixel.primitive == primitive; };
}

gpu::Context* device() { return shared_device().context.get(); }
const std::string& no_device_reason() { return shared_device().reason; }

scene::Camera close_up_camera(glm::vec3 eye, glm::vec3 target) {
    scene::Camera camera;
    camera.position = eye;
    camera.forward = glm::normalize(target - eye);
    camera.up = glm::normalize(glm::vec3(0.0f, 1.0f, 0.0f) - camera.forward.y * camera.forward);
    camera.yfov = glm::radians(40.0f);
    camera.znear = 0.01f;
    camera.zfar = 50.0f;
    return camera;
}

scene::Scene load_scene(const std::string& relative_path) {
    return scene::load_gltf(std::filesystem::path(XILIGHT_SOURCE_DIR) / relative_path);
}

bool has_warning(const scene::Scene& scene, const std::string& text) {
    return std::any_of(scene.warnings.begin(), scene.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

render::FrameResult render_checked(const scene::Scene& scene, const render::RenderSettings& settings) {
    gpu::Context& context = *device();
    const std::size_t messages_before = context.validation_messages();
    render::FrameResult frame;
    {
        render::Renderer renderer(context, scene, settings);
        frame = renderer.render();
    }
    EXPECT_EQ(context.validation_messages(), messages_before) << "the validation layers reported messages";
    return frame;
}

glm::vec3 rgb(const render::FrameResult& frame, std::size_t pixel) {
    return {frame.rgba[4 * pixel], frame.rgba[4 * pixel + 1], frame.rgba[4 * pixel + 2]};
}

std::size_t bad_values(const render::FrameResult& frame) {
    return std::size_t(std::count_if(frame.rgba.begin(), frame.rgba.end(),
                                     [](float v) { return !std::isfinite(v) || v < 0.0f; }));
}

std::string ShadowErrors::describe(float band) const {
    std::ostringstream text;
    text << lit << " lit and " << shadowed << " shadowed receiver pixels more than " << band
         << " texels from a shadow edge: acne " << acne << " (" << percent(acne, lit) << "), leaks " << leaks << " ("
         << percent(leaks, shadowed) << "); wrong pixels lie within " << texels(worst_acne_texels) << " (acne) and "
         << texels(worst_leak_texels) << " (leaks) texels of an edge";
    return text.str();
}

HardCase::HardCase(std::string name, scene::Scene scene, std::uint32_t shadow_map)
    : name_(std::move(name)), scene_(std::move(scene)), shadow_map_(shadow_map) {}

render::RenderSettings HardCase::settings(render::Technique technique) const {
    render::RenderSettings settings;
    settings.technique = technique;
    settings.size = image_size;
    settings.shadow_map = shadow_map_;
    settings.indirect = render::Indirect::none;  // the shadows alone
    // One sample per pixel, at its centre, where the ground truth's ray goes:
    // a multisampled pixel on a geometric edge blends two surfaces, neither
    // lit nor in shadow.
    settings.msaa = 1;
    return settings;
}

const render::FrameResult& HardCase::cached(const std::string& key, render::RenderSettings settings) {
    auto found = frames_.find(key);
    if (found == frames_.end()) found = frames_.emplace(key, render_checked(scene_, settings)).first;
    return found->second;
}

const render::FrameResult& HardCase::phong() { return cached("phong", settings(render::Technique::phong)); }
const render::FrameResult& HardCase::hard() { return cached("hard", settings(render::Technique::hard)); }
const render::FrameResult& HardCase::seed() { return cached("seed", settings(render::Technique::seed)); }
const render::FrameResult& HardCase::soft() { return cached("soft", settings(render::Technique::soft)); }

const render::FrameResult& HardCase::seed_without_radius() {
    render::RenderSettings s = settings(render::Technique::seed);
    s.radius = 0.0f;
    return cached("seed r=0", s);
}

render::LightView HardCase::light_view() const {
    // As the renderer fits it: with cascades where the camera calls for them.
    render::RenderSettings fitted = settings(render::Technique::hard);
    fitted.shadow_map = std::min(fitted.shadow_map, device()->max_image_dimension());
    std::vector<std::string> notes;
    return render::fit_light_views(scene_, fitted, notes).front();
}

const std::vector<PixelTruth>& HardCase::truth() {
    if (!truth_) truth_ = compute_ground_truth(scene_, image_size, light_view(), phong());
    return *truth_;
}

bool HardCase::rendered_in_shadow(std::size_t pixel) { return rgb(hard(), pixel) != rgb(phong(), pixel); }

ShadowErrors HardCase::shadow_errors(float band, const std::function<bool(const PixelTruth&)>& include) {
    ShadowErrors errors;
    const auto& pixels = truth();
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const PixelTruth& pixel = pixels[i];
        if (pixel.kind != PixelKind::receiver || (include && !include(pixel))) continue;
        const bool wrong = rendered_in_shadow(i) == pixel.lit;
        float& worst = pixel.lit ? errors.worst_acne_texels : errors.worst_leak_texels;
        if (wrong) worst = std::max(worst, pixel.edge_texels);
        if (pixel.edge_texels <= band) continue;
        (pixel.lit ? errors.lit : errors.shadowed)++;
        if (wrong) (pixel.lit ? errors.acne : errors.leaks)++;
    }
    return errors;
}

void HardCase::expect_common_properties() {
    const std::size_t bad = bad_values(phong()) + bad_values(hard()) + bad_values(seed()) +
                            bad_values(seed_without_radius());
    EXPECT_EQ(bad, 0u) << "NaN, infinite or negative values";

    // ξ in [0, 1]: with no ambient light, seed is ξ times phong in shadow and
    // equal to phong where lit, so 0 <= seed <= phong everywhere.
    std::size_t outside = 0, shadowed = 0, lit_differs = 0;
    float xi_min = 1.0f, xi_max = 0.0f;
    const auto& pixels = truth();
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const glm::vec3 s = rgb(seed(), i), p = rgb(phong(), i);
        if (glm::any(glm::lessThan(s, glm::vec3(0.0f))) || glm::any(glm::greaterThan(s, p))) ++outside;
        if (pixels[i].kind != PixelKind::receiver) continue;
        if (!rendered_in_shadow(i)) {
            lit_differs += s != p;
            continue;
        }
        const glm::vec3 emission = scene_.materials.at(scene_.primitives[pixels[i].primitive].material).emission;
        const glm::vec3 direct = p - emission;
        const int c = direct.r >= direct.g && direct.r >= direct.b ? 0 : direct.g >= direct.b ? 1 : 2;
        const float xi = (s[c] - emission[c]) / direct[c];
        xi_min = std::min(xi_min, xi);
        xi_max = std::max(xi_max, xi);
        ++shadowed;
    }
    EXPECT_EQ(outside, 0u) << "pixels where seed is not between 0 and phong";
    EXPECT_EQ(lit_differs, 0u) << "lit pixels where seed differs from phong";
    if (shadowed == 0) xi_min = xi_max = 1.0f;

    // seed with r = 0 tests all N samples at the point itself.
    std::size_t judged = 0, differ = 0, differ_near_edges = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        if (pixels[i].kind == PixelKind::silhouette) continue;
        const bool same = rgb(seed_without_radius(), i) == rgb(hard(), i);
        if (pixels[i].kind == PixelKind::receiver && pixels[i].edge_texels <= edge_band_texels) {
            differ_near_edges += !same;
            continue;
        }
        ++judged;
        differ += !same;
    }
    EXPECT_EQ(differ, 0u) << "pixels away from shadow edges where seed with r = 0 differs from hard";

    std::ostringstream text;
    text << "NaN/Inf/negative values: " << bad << " (limit 0); xi over " << shadowed << " shadowed pixels in ["
         << xi_min << ", " << xi_max << "] (limit [0, 1]), seed outside [0, phong]: " << outside
         << " pixels (limit 0); seed r=0 vs hard: " << differ << " of " << judged
         << " pixels differ (limit 0), " << differ_near_edges << " within " << edge_band_texels
         << " texels of an edge (not judged)";
    report(text.str());
}

void HardCase::report(const std::string& text) const {
    std::printf("[%s] %s\n", name_.c_str(), text.c_str());
    std::fflush(stdout);
}

}  // namespace xilight::hard
