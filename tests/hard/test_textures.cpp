// Textured models render their textures where they belong: for each face of
// scenes/models/'s textured boxes and quads, the rendered image correlates
// with the texture the face maps (its texture coordinates, transform and
// sampler's wrap applied on the CPU), and a mapping flipped upside down does
// not. Each model renders as a user would see it: default camera, the default
// sun and sky, indirect light on.
#include "ground_truth.hpp"
#include "hard_case.hpp"
#include "image/image_io.hpp"
#include "no_device.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace xilight::hard {
namespace {

constexpr glm::uvec2 texture_image_size{160, 160};
constexpr std::size_t min_face_pixels = 150;
// texcoords_box's occlusion texture darkens its faces' borders in the
// ambient light, which its base colour alone does not predict: 0.875 there,
// 0.93 and more elsewhere; a flipped mapping scores 0.3 or less.
constexpr double min_correlation = 0.85;

double luminance(glm::dvec3 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

double wrap(double t, int mode) {
    if (mode == 33071) return std::clamp(t, 0.0, 1.0);  // CLAMP_TO_EDGE
    if (mode == 33648) {                                 // MIRRORED_REPEAT
        const double period = t - 2.0 * std::floor(t / 2.0);
        return period <= 1.0 ? period : 2.0 - period;
    }
    return t - std::floor(t);  // REPEAT
}

// The texture's linear luminance at `uv`, bilinear between texel centres.
double texture_luminance(const scene::Scene& scene, const scene::Texture& texture, glm::dvec2 uv) {
    const scene::Image& image = scene.images.at(texture.image);
    const double x = wrap(uv.x, texture.wrap_s) * image.width - 0.5, y = wrap(uv.y, texture.wrap_t) * image.height - 0.5;
    auto texel = [&](double tx, double ty) {
        const auto ix = std::size_t(std::clamp(tx, 0.0, double(image.width - 1)));
        const auto iy = std::size_t(std::clamp(ty, 0.0, double(image.height - 1)));
        const std::uint8_t* p = &image.rgba[4 * (iy * image.width + ix)];
        return luminance({image::srgb_decode(p[0]), image::srgb_decode(p[1]), image::srgb_decode(p[2])});
    };
    const double fx = x - std::floor(x), fy = y - std::floor(y), x0 = std::floor(x), y0 = std::floor(y);
    return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
           fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

double pearson(const std::vector<std::pair<double, double>>& samples) {
    double mx = 0, my = 0;
    for (const auto& [x, y] : samples) mx += x, my += y;
    mx /= double(samples.size()), my /= double(samples.size());
    double sxy = 0, sxx = 0, syy = 0;
    for (const auto& [x, y] : samples) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx), syy += (y - my) * (y - my);
    return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

struct FaceCorrelation {
    std::size_t pixels = 0;
    double mapped = 0.0;   // with the model's mapping
    double flipped = 0.0;  // with v mirrored: what a loader that flips images would show
};

// Per face (primitive and normal) seen by at least min_face_pixels pixels
// away from its edges.
std::vector<FaceCorrelation> face_correlations(const std::string& model) {
    const scene::Scene scene = load_scene("scenes/models/" + model);
    render::RenderSettings settings;
    settings.size = texture_image_size;
    settings.msaa = 1;  // each pixel shades its centre, where the rays below go
    settings.sky = scene.default_sky;
    const render::FrameResult frame = render_checked(scene, settings);
    EXPECT_EQ(bad_values(frame), 0u);

    const RayCaster caster(scene);
    const glm::dvec3 eye = scene.camera.position;
    struct Samples {
        std::vector<std::pair<double, double>> mapped, flipped;
    };
    std::map<std::pair<std::size_t, std::tuple<int, int, int>>, Samples> faces;
    const glm::uvec2 size = texture_image_size;
    for (std::uint32_t y = 1; y + 1 < size.y; ++y) {
        for (std::uint32_t x = 1; x + 1 < size.x; ++x) {
            const auto hit = caster.camera_hit(eye, camera_ray(scene, size, x + 0.5, y + 0.5));
            if (!hit) continue;
            // Pixels whose neighbours see another face straddle an edge.
            const glm::dvec3 n = hit->normal;
            bool interior = true;
            for (const glm::ivec2 d : {glm::ivec2(-1, 0), glm::ivec2(1, 0), glm::ivec2(0, -1), glm::ivec2(0, 1)}) {
                const auto other = caster.camera_hit(eye, camera_ray(scene, size, x + d.x + 0.5, y + d.y + 0.5));
                interior = interior && other && other->primitive == hit->primitive && glm::dot(other->normal, n) > 0.999;
            }
            if (!interior) continue;
            const scene::Primitive& primitive = scene.primitives[hit->primitive];
            const scene::Material& material = scene.materials[primitive.material];
            if (!material.base_color_texture.present()) continue;
            const scene::TextureRef& ref = material.base_color_texture;
            auto uv_of = [&](std::size_t corner) {
                const scene::Vertex& v = primitive.vertices[primitive.indices[hit->first_index + corner]];
                return glm::dvec2(ref.texcoord == 1 ? v.uv1 : v.uv0);
            };
            const glm::dvec2 uv = (1.0 - hit->barycentric.x - hit->barycentric.y) * uv_of(0) +
                                  hit->barycentric.x * uv_of(1) + hit->barycentric.y * uv_of(2);
            const glm::dvec2 mapped = glm::dvec2(glm::dmat3(ref.transform) * glm::dvec3(uv, 1.0));
            const scene::Texture& texture = scene.textures.at(std::size_t(ref.texture));
            const double rendered = luminance(glm::dvec3(rgb(frame, std::size_t(y) * size.x + x)));
            const auto key = std::make_pair(hit->primitive, std::make_tuple(int(std::lround(n.x * 100)),
                                                                            int(std::lround(n.y * 100)),
                                                                            int(std::lround(n.z * 100))));
            faces[key].mapped.push_back({rendered, texture_luminance(scene, texture, mapped)});
            faces[key].flipped.push_back({rendered, texture_luminance(scene, texture, {mapped.x, 1.0 - mapped.y})});
        }
    }
    std::vector<FaceCorrelation> result;
    for (const auto& [key, samples] : faces) {
        if (samples.mapped.size() < min_face_pixels) continue;
        result.push_back({samples.mapped.size(), pearson(samples.mapped), pearson(samples.flipped)});
    }
    return result;
}

class Textures : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        if (!device()) XILIGHT_NO_DEVICE(no_device_reason());
    }
};

TEST_P(Textures, EachFaceShowsTheTextureItMaps) {
    const std::vector<FaceCorrelation> faces = face_correlations(GetParam());
    ASSERT_GE(faces.size(), 2u) << "too few faces in view to judge";
    for (const FaceCorrelation& face : faces) {
        std::cout << GetParam() << ": face of " << face.pixels << " pixels: correlation " << face.mapped
                  << " (limit " << min_correlation << "), flipped mapping " << face.flipped << "\n";
        EXPECT_GE(face.mapped, min_correlation);
        EXPECT_LT(face.flipped, face.mapped - 0.3) << "the test tells a flipped texture from a right one";
    }
}

INSTANTIATE_TEST_SUITE_P(Models, Textures,
                         ::testing::Values("textured_box.gltf", "textured_box.glb", "textured_box_external/textured_box.gltf",
                                           "texcoords_box.gltf", "texture_transform.gltf"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             std::string name = info.param;
                             for (char& c : name) {
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             }
                             return name;
                         });

}  // namespace
}  // namespace xilight::hard
