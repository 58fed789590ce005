// The frames whose barrier plans are kept in frame_plans/, shared by the
// GPU-free test that declares them (test_frame_plan.cpp) and the e2e test
// that checks the renderer runs the same ones (tests/e2e/test_frame_plans.cpp):
// the cases, their settings, and the memory sizes both plan with.
#pragma once

#include "render/settings.hpp"
#include "xilight/graph/plan.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace xilight::frame_plans {

struct Case {
    const char* name;  // frame_plans/NAME.txt
    render::Technique technique;
    render::Indirect indirect;
    std::uint32_t msaa = render::RenderSettings{}.msaa;
    const char* show = nullptr;  // a debug view (RenderSettings::show)
};

using render::Indirect;
using render::Technique;

inline constexpr std::array cases{
    Case{"phong_constant", Technique::phong, Indirect::constant},
    Case{"hard_constant", Technique::hard, Indirect::constant},
    Case{"seed_constant", Technique::seed, Indirect::constant},
    Case{"pcf_constant", Technique::pcf, Indirect::constant},
    Case{"pcss_constant", Technique::pcss, Indirect::constant},
    Case{"soft_constant", Technique::soft, Indirect::constant},
    Case{"phong_probes", Technique::phong, Indirect::probes},
    Case{"hard_probes", Technique::hard, Indirect::probes},
    Case{"soft_probes", Technique::soft, Indirect::probes},
    Case{"hard_none", Technique::hard, Indirect::none},
    // Without multisampling: no resolve, no multisampled image.
    Case{"hard_constant_msaa1", Technique::hard, Indirect::constant, 1},
    // The probe view draws into the multisampled images and resolves them.
    Case{"hard_probes_shown", Technique::hard, Indirect::probes, render::RenderSettings{}.msaa, "probes"},
};

// The Cornell box's frame for a case, small so that the text stays short.
inline render::RenderSettings settings(const Case& c) {
    render::RenderSettings s;
    s.technique = c.technique;
    s.indirect = c.indirect;
    s.size = {64, 64};
    s.shadow_map = 256;
    s.light_samples = 4;       // soft: four eyes
    s.probes.max_updates = 2;  // the loop's shape, twice
    s.msaa = c.msaa;
    if (c.show) s.show = {c.show};
    return s;
}

// Memory requirements from the formats' texel sizes, as a device's would be,
// so that the transients share memory as they do on lavapipe and the text
// does not depend on the device.
inline graph::CompileOptions fake_device() {
    graph::CompileOptions options;
    options.memory = [](const graph::ResourceDecl& r, VkImageUsageFlags, VkBufferUsageFlags) {
        if (!r.is_image) return graph::MemoryRequirements{r.buffer.size, 256, ~0u};
        const VkFormat f = r.image.format;
        const VkDeviceSize texel = f == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : f == VK_FORMAT_R32G32_SFLOAT ? 8 : 4;
        const VkDeviceSize layers = VkDeviceSize{r.image.array_layers} * r.image.samples;
        return graph::MemoryRequirements{texel * layers * r.image.extent.width * r.image.extent.height, 64, ~0u};
    };
    return options;
}

}  // namespace xilight::frame_plans
