// Broken geometry the loader repairs: degenerate triangles (a repeated
// corner, collinear corners far outside the scene, coincident vertices) are
// dropped, zero-length and NaN normals and a missing NORMAL are recomputed
// from the geometry, each with a warning. The result must render exactly the
// image of the same scene written cleanly.
#include "hard_case.hpp"

namespace xilight::hard {
namespace {

std::size_t differing_pixels(const render::FrameResult& a, const render::FrameResult& b) {
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.rgba.size() / 4; ++i) differing += rgb(a, i) != rgb(b, i);
    return differing;
}

using Degenerate = HardCaseTest;

TEST_F(Degenerate, RepairedGeometryRendersLikeTheCleanScene) {
    HardCase broken("degenerate", load_scene("scenes/hard/degenerate.gltf"));
    HardCase clean("degenerate_reference", load_scene("scenes/hard/degenerate_reference.gltf"));
    EXPECT_TRUE(has_warning(broken.scene(), "recomputed 4 zero-length or NaN normals"));
    EXPECT_TRUE(has_warning(broken.scene(), "dropped 3 degenerate triangles"));
    EXPECT_TRUE(has_warning(broken.scene(), "computed flat normals for 1 primitives without NORMAL"));
    EXPECT_TRUE(clean.scene().warnings.empty());
    for (const auto& primitive : broken.scene().primitives) {
        for (const auto& vertex : primitive.vertices) {
            EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-6f) << "every normal is a unit vector";
        }
    }
    EXPECT_EQ(broken.scene().bounds.max, clean.scene().bounds.max) << "the dropped triangles' vertices are gone";

    const std::size_t pixels = broken.phong().rgba.size() / 4;
    for (const auto& [technique, a, b] :
         {std::tuple{"phong", &broken.phong(), &clean.phong()}, std::tuple{"hard", &broken.hard(), &clean.hard()},
          std::tuple{"seed", &broken.seed(), &clean.seed()}}) {
        const std::size_t differing = differing_pixels(*a, *b);
        broken.report(std::string(technique) + ": " + std::to_string(differing) + " of " + std::to_string(pixels) +
                      " pixels differ from the clean scene's (limit 0)");
        EXPECT_EQ(differing, 0u) << technique;
    }
    broken.expect_common_properties();
}

}  // namespace
}  // namespace xilight::hard
