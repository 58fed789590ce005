// Scenes far from their file's origin (issue 29, docs/robustness.md): survey
// coordinates, a CAD assembly's offset. With the offset in the node
// transforms, the loader composes it in double precision and moves the scene
// to render space (scene/render_space.hpp), so the image at 10^3 to 10^7
// times the scene's size from the origin is the image at the origin, within
// the golden tolerance, for every light type. Where a file bakes the offset
// into its float32 vertices, precision is lost before xilight reads it: then
// the image holds only as long as the loader gives no warning.
//
// The scenes are the source tree's, moved in memory: a root node above the
// file's roots carries the offset (and a scale), or the offset is added to
// the vertices themselves.
#include "hard_case.hpp"
#include "support/base64.hpp"
#include "image/display.hpp"
#include "image/image_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace xilight::hard {
namespace {

// The golden tolerance of cmake/XilightGoldenTest.cmake, on 8-bit display values.
constexpr double golden_fail = XILIGHT_GOLDEN_FAIL;
constexpr double golden_fail_percent = XILIGHT_GOLDEN_FAIL_PERCENT;
constexpr double golden_psnr_min = XILIGHT_GOLDEN_PSNR_MIN;
// The bound for the scaled scenes: every pixel within 0.01.
constexpr double scale_largest = 0.01;
// The warning the loader gives where a file holds its positions coarsely.
constexpr const char* precision_warning = "holds its positions to";

nlohmann::json read_document(const std::string& relative_path) {
    std::ifstream in(std::string(XILIGHT_SOURCE_DIR) + "/" + relative_path);
    return nlohmann::json::parse(in);
}

scene::Scene load(const nlohmann::json& document, const std::string& name) {
    const std::string text = document.dump();
    return scene::load_gltf_from_memory({reinterpret_cast<const unsigned char*>(text.data()), text.size()},
                                        std::filesystem::path(XILIGHT_SOURCE_DIR) / "scenes" / (name + ".gltf"));
}

// The document with its scene's roots under one node that moves them by
// `offset` and scales them by `scale`; the camera's planes, the lights'
// radii and the punctual lights' intensities (inverse square) scale with it.
nlohmann::json placed(nlohmann::json document, glm::dvec3 offset, double scale) {
    nlohmann::json& roots = document["scenes"][0]["nodes"];
    document["nodes"].push_back({{"name", "far_from_origin"},
                                 {"translation", {offset.x, offset.y, offset.z}},
                                 {"scale", {scale, scale, scale}},
                                 {"children", roots}});
    roots = {document["nodes"].size() - 1};
    for (auto& camera : document["cameras"]) {
        for (const char* plane : {"znear", "zfar"}) {
            if (camera["perspective"].contains(plane)) camera["perspective"][plane] = double(camera["perspective"][plane]) * scale;
        }
    }
    if (document.contains("extensions") && document["extensions"].contains("KHR_lights_punctual")) {
        for (auto& light : document["extensions"]["KHR_lights_punctual"]["lights"]) {
            if (light["type"] != "directional") light["intensity"] = light.value("intensity", 1.0) * scale * scale;
            if (light.contains("extras") && light["extras"].contains("radius")) {
                light["extras"]["radius"] = double(light["extras"]["radius"]) * scale;
            }
        }
    }
    return document;
}

// The document with `offset` added to every vertex, in float32 as a file
// stores it, and to the translation of the nodes that carry a camera or a
// light (the scenes' mesh nodes have no transform).
nlohmann::json baked(nlohmann::json document, glm::dvec3 offset) {
    std::string& uri = document["buffers"][0]["uri"].get_ref<std::string&>();
    const std::size_t comma = uri.find(',');
    std::vector<unsigned char> buffer = test::base64_decode(uri.substr(comma + 1));
    std::vector<bool> moved(document["accessors"].size(), false);
    for (const auto& mesh : document["meshes"]) {
        for (const auto& primitive : mesh["primitives"]) {
            const std::size_t index = primitive["attributes"]["POSITION"];
            if (moved[index]) continue;
            moved[index] = true;
            nlohmann::json& accessor = document["accessors"][index];
            const nlohmann::json& view = document["bufferViews"][std::size_t(accessor["bufferView"])];
            const std::size_t start = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
            glm::vec3 low(INFINITY), high(-INFINITY);
            for (std::size_t v = 0; v < accessor["count"]; ++v) {
                glm::vec3 p;
                std::memcpy(&p, &buffer[start + 12 * v], 12);
                p = glm::vec3(glm::dvec3(p) + offset);
                std::memcpy(&buffer[start + 12 * v], &p, 12);
                low = glm::min(low, p);
                high = glm::max(high, p);
            }
            accessor["min"] = {low.x, low.y, low.z};
            accessor["max"] = {high.x, high.y, high.z};
        }
    }
    uri = uri.substr(0, comma + 1) + test::base64_encode(buffer);
    for (auto& node : document["nodes"]) {
        if (node.contains("mesh") && (node.contains("translation") || node.contains("matrix"))) {
            throw std::logic_error("baked(): mesh nodes must have no transform");
        }
        if (node.contains("camera") || node.contains("extensions")) {
            const std::vector<double> t = node.value("translation", std::vector<double>{0.0, 0.0, 0.0});
            node["translation"] = {t[0] + offset.x, t[1] + offset.y, t[2] + offset.z};
        }
    }
    return document;
}

// Two frames as their PNGs would store them (8-bit sRGB of the radiance,
// clipped), compared as the golden tests compare files.
struct Difference {
    std::size_t over = 0;  // pixels with a channel beyond golden_fail
    double percent = 0.0;  // of all pixels
    double psnr = INFINITY;
    double largest = 0.0;
    bool within_golden_tolerance() const { return percent <= golden_fail_percent && psnr >= golden_psnr_min; }
    std::string describe() const {
        char text[200];
        std::snprintf(text, sizeof text, "%zu pixels (%.3f%%) over %g, PSNR %.1f dB, largest difference %.3f", over,
                      percent, golden_fail, psnr, largest);
        return text;
    }
};

Difference compare_displayed(const render::FrameResult& origin, const render::FrameResult& far) {
    auto code = [](const render::FrameResult& f, std::size_t pixel) {
        const glm::vec3 v = image::display_linear(rgb(f, pixel), image::Display{});
        return glm::vec3(std::round(255.0f * image::srgb_encode(std::min(v.x, 1.0f))),
                         std::round(255.0f * image::srgb_encode(std::min(v.y, 1.0f))),
                         std::round(255.0f * image::srgb_encode(std::min(v.z, 1.0f)))) / 255.0f;
    };
    Difference d;
    const std::size_t pixels = origin.rgba.size() / 4;
    double squared = 0.0;
    for (std::size_t i = 0; i < pixels; ++i) {
        const glm::vec3 e = glm::abs(code(origin, i) - code(far, i));
        const double worst = std::max({e.x, e.y, e.z});
        d.largest = std::max(d.largest, worst);
        d.over += worst > golden_fail;
        squared += double(glm::dot(e, e));
    }
    d.percent = 100.0 * double(d.over) / double(pixels);
    if (squared > 0.0) d.psnr = -10.0 * std::log10(squared / double(3 * pixels));
    return d;
}

render::RenderSettings default_settings() {
    render::RenderSettings settings;  // the default frame: soft shadows, the probes' indirect light
    settings.size = image_size;
    return settings;
}

// The scenes, one per light type, and their image at the origin.
struct Case {
    const char* name;
    const char* file;
};
constexpr Case cases[] = {
    {"cornell_area", "scenes/cornell_box.gltf"},     // the scene: an area light
    {"room_point", "scenes/seams/box_point.gltf"},   // a closed room of quads with a window
    {"room_spot", "scenes/seams/box_spot.gltf"},
    {"room_sun", "scenes/seams/box_sun.gltf"},
    {"open_sky_sun", "scenes/gi/open_sky.gltf"},     // outdoors: a sun, its cascades and a sky
};

// gtest names a parameter by this in its logs.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

struct AtOrigin {
    scene::Scene scene;
    render::FrameResult frame;
    double size;  // the bounds' diagonal
};

const AtOrigin& at_origin(const Case& c) {
    static std::map<std::string, AtOrigin> rendered;
    auto found = rendered.find(c.name);
    if (found == rendered.end()) {
        scene::Scene scene = load_scene(c.file);
        const double size = glm::length(glm::dvec3(scene.bounds.extent()));
        render::FrameResult frame = render_checked(scene, default_settings());
        found = rendered.emplace(c.name, AtOrigin{std::move(scene), std::move(frame), size}).first;
    }
    return found->second;
}

// Off the axes, so that every coordinate is large.
glm::dvec3 offset_of(double times_size, double size) { return glm::dvec3(1.0, 0.5, -1.0) * times_size * size; }

class FarFromOrigin : public HardCaseTest, public ::testing::WithParamInterface<std::tuple<Case, double>> {};

TEST_P(FarFromOrigin, OffsetInTheNodesRendersTheImageAtTheOrigin) {
    const auto& [c, times_size] = GetParam();
    const AtOrigin& origin = at_origin(c);
    const std::string name = std::string(c.name) + " at " + number("%.0e", times_size) + " times its size";
    HardCase far(name, load(placed(read_document(c.file), offset_of(times_size, origin.size), 1.0), c.name));
    EXPECT_FALSE(has_warning(far.scene(), precision_warning)) << "the offset is in the nodes: nothing is lost";
    const Difference d = compare_displayed(origin.frame, render_checked(far.scene(), default_settings()));
    far.report("against the origin: " + d.describe() + " (golden tolerance: " + number("%g", golden_fail_percent) +
               "% over " + number("%g", golden_fail) + ", PSNR " + number("%g", golden_psnr_min) + " dB)");
    EXPECT_TRUE(d.within_golden_tolerance()) << d.describe();
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<Case, double>>& info) {
    return std::string(std::get<0>(info.param).name) + "_1e" + std::to_string(int(std::lround(std::log10(std::get<1>(info.param)))));
}

INSTANTIATE_TEST_SUITE_P(Offsets, FarFromOrigin,
                         ::testing::Combine(::testing::ValuesIn(cases), ::testing::Values(1e3, 1e4, 1e5, 1e6, 1e7)),
                         case_name);

using FarFromOriginScaled = HardCaseTest;

// Scaled by 10^-3 and 10^3 at the origin: every pixel within 0.01 of scale 1.
// Scaled and moved (the case: a 0.55-unit box 18,000 times its size
// away): the golden tolerance, as for the offsets at scale 1.
TEST_F(FarFromOriginScaled, CornellBoxScaledAndMovedRendersTheImageAtTheOrigin) {
    const Case& c = cases[0];
    const AtOrigin& origin = at_origin(c);
    for (const auto& [scale, times_size] : {std::pair{1e-3, 0.0}, std::pair{1e3, 0.0}, std::pair{1e-3, 1.8e4},
                                            std::pair{1e3, 1e6}}) {
        const glm::dvec3 offset = offset_of(times_size, origin.size * scale);
        HardCase far("cornell_box scaled " + number("%g", scale) + " at " + number("%g", times_size) + " times its size",
                     load(placed(read_document(c.file), offset, scale), c.name));
        const Difference d = compare_displayed(origin.frame, render_checked(far.scene(), default_settings()));
        if (times_size == 0.0) {
            far.report("against scale 1: " + d.describe() + " (limit: every pixel within " + number("%g", scale_largest) + ")");
            EXPECT_LE(d.largest, scale_largest) << "scale " << scale;
        } else {
            far.report("against scale 1 at the origin: " + d.describe());
            EXPECT_TRUE(d.within_golden_tolerance()) << "scale " << scale << ", " << times_size << " times its size";
        }
    }
}

using FarFromOriginBaked = HardCaseTest;

// The offset in the file's float32 vertices: at 10^3 times the scene's size
// they still hold it (no warning, the image at the origin); at 10^4 and beyond
// the loader says how coarse they are.
TEST_F(FarFromOriginBaked, VerticesFarFromTheirOriginRenderTheImageOrWarn) {
    const Case& c = cases[0];
    const AtOrigin& origin = at_origin(c);
    for (const double times_size : {1e3, 1e4, 1e5}) {
        HardCase far("cornell_box baked at " + number("%.0e", times_size) + " times its size",
                     load(baked(read_document(c.file), offset_of(times_size, origin.size)), c.name));
        const bool warned = has_warning(far.scene(), precision_warning);
        const Difference d = compare_displayed(origin.frame, render_checked(far.scene(), default_settings()));
        far.report(std::string(warned ? "warned" : "no warning") + "; against the origin: " + d.describe());
        if (times_size <= 1e3) {
            EXPECT_FALSE(warned);
            EXPECT_TRUE(d.within_golden_tolerance()) << d.describe();
        } else {
            EXPECT_TRUE(warned) << "float32 at " << times_size << " times the scene's size";
        }
    }
}

}  // namespace
}  // namespace xilight::hard
