// A renderer that replaces another when only the scene's pose changed (the
// viewer playing an animation; Renderer's `replaced`), on the device with the
// validation layers: it renders the image a fresh renderer of the new pose
// renders, and its probes start from the light the old pose converged to.
#include "cornell_box_device.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>

namespace xilight::render {
namespace {

class NewPose : public CornellBoxDevice {
protected:
    void TearDown() override {
        if (context_) {
            EXPECT_EQ(context_->validation_messages(), 0u) << "the validation layers reported messages";
        }
    }

    static RenderSettings settings(bool progressive) {
        RenderSettings s;
        s.size = {96, 96};
        s.shadow_map = 256;
        s.probes.progressive = progressive;
        return s;
    }

    // The box with its last primitive that is no emitter (a block) moved
    // along +x by a tenth of the room: a pose that moves shadows and light.
    static scene::Scene moved_block() {
        scene::Scene s = *scene_;
        for (std::size_t p = s.primitives.size(); p-- > 0;) {
            if (s.materials.at(s.primitives[p].material).is_emissive()) continue;
            for (scene::Vertex& v : s.primitives[p].vertices) v.position.x += 0.1f * s.bounds.extent().x;
            break;
        }
        return s;
    }

    // Mean absolute difference of the RGB channels.
    static double difference(const FrameResult& a, const FrameResult& b) {
        double sum = 0.0;
        for (std::size_t i = 0; i < a.rgba.size(); ++i)
            if (i % 4 != 3) sum += std::abs(double(a.rgba[i]) - double(b.rgba[i]));
        return sum / (0.75 * double(a.rgba.size()));
    }
};

TEST_F(NewPose, ReplacingRendererRendersTheFreshImageBitForBit) {
    const scene::Scene moved = moved_block();
    Renderer before(*context_, *scene_, settings(false));
    const FrameResult first = before.render();
    Renderer replacing(*context_, moved, settings(false), {}, ShaderCode::built_in(), &before);
    const FrameResult replaced = replacing.render();
    const FrameResult fresh = Renderer(*context_, moved, settings(false)).render();
    EXPECT_EQ(replaced.rgba, fresh.rgba);
    EXPECT_GT(difference(first, fresh), 1e-4) << "the moved block changes the image";
}

TEST_F(NewPose, ProbesStartFromTheLightTheLastPoseConvergedTo) {
    const scene::Scene moved = moved_block();
    const FrameResult converged = Renderer(*context_, moved, settings(false)).render();
    Renderer before(*context_, *scene_, settings(true));
    for (int frame = 0; frame < 12; ++frame) before.render();  // one update of the probes a frame, as the viewer's
    Renderer replacing(*context_, moved, settings(true), {}, ShaderCode::built_in(), &before);
    const FrameResult warm = replacing.render();
    const FrameResult cold = Renderer(*context_, moved, settings(true)).render();
    ASSERT_TRUE(warm.gi && cold.gi);
    EXPECT_EQ(warm.gi->updates, 1u) << "the updates start again";
    // After one update from nothing, the indirect light has one bounce; from
    // the last pose's light, it is nearly the converged image of the new one.
    const double from_last = difference(warm, converged), from_nothing = difference(cold, converged);
    std::printf("mean difference from the converged image after one update: from the last pose %.3g, from nothing %.3g\n",
                from_last, from_nothing);
    EXPECT_LT(from_last, 0.5 * from_nothing) << "from the last pose " << from_last << ", from nothing " << from_nothing;
}

}  // namespace
}  // namespace xilight::render
