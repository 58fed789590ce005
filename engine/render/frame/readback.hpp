// The frame's radiance copied into a host-visible buffer (xilight render).
#pragma once

#include "render/frame/feature.hpp"

#include <glm/glm.hpp>

namespace xilight::render {

class Readback final : public FrameFeature {
public:
    // `target`: rgba32f rows of `size`, top to bottom.
    Readback(graph::ImportedBuffer target, glm::uvec2 size) : target_(std::move(target)), size_(size) {}
    void add_passes(graph::Graph& g, FrameBlackboard& board) override;
    const char* name() const override { return "readback"; }

private:
    graph::ImportedBuffer target_;
    glm::uvec2 size_;
};

}  // namespace xilight::render
