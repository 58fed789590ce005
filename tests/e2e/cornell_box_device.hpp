// What the end-to-end suites share: the Cornell box and one Vulkan device with
// the validation layers and synchronization validation, made once per suite.
// A suite without a device skips, saying why.
#pragma once

#include "gpu/context.hpp"
#include "no_device.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace xilight::render {

class CornellBoxDevice : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        scene_ = std::make_unique<scene::Scene>(scene::load_gltf(XILIGHT_SOURCE_DIR "/scenes/cornell_box.gltf"));
        try {
            context_ = std::make_unique<gpu::Context>(gpu::ContextOptions{.validation = true});
        } catch (const std::exception& e) {
            skip_reason_ = e.what();
        }
    }
    static void TearDownTestSuite() {
        context_.reset();
        scene_.reset();
    }
    void SetUp() override {
        if (!context_) XILIGHT_NO_DEVICE(skip_reason_);
    }

    static inline std::unique_ptr<scene::Scene> scene_;
    static inline std::unique_ptr<gpu::Context> context_;
    static inline std::string skip_reason_;
};

}  // namespace xilight::render
