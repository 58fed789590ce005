// The scene's draws as the frame's passes record them: with the camera (the
// forward pass and the probes' surface pass) or into a shadow-map layer.
#pragma once

#include "render/material_set.hpp"
#include "render/pipelines.hpp"
#include "render/scene_buffers.hpp"
#include "xilight/graph/graph.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace xilight::render {

// The buffers every pass may use: the frame's uniforms (written by the host
// for each frame) and the scene's geometry.
struct SceneGeometry {
    static constexpr const char* blackboard_name = "uniforms and scene geometry";
    graph::BufferHandle uniforms, vertices, indices;
};

// Before a pass draws vertices its shader makes (a full-screen triangle, the
// probes' spheres): the viewport and scissor over the pass's extent, no depth
// bias, and `p` bound with the graph's set 0.
void begin_shader_made_draw(const graph::PassContext& pass, const PassPipeline& p);

class SceneDrawing {
public:
    // `materials`: each draw's set 1 (null in the GPU-free tests, which record nothing).
    SceneDrawing(const std::vector<Draw>& draws, const MaterialSet* materials);
    // Where the camera is: blended draws are drawn farthest first.
    void set_eye(glm::vec3 eye) { eye_ = eye; }

    // Every draw with `p` over the pass's render area. With `materials` (the
    // forward pass), each draw's material is bound as set 1 and BLEND ones are
    // drawn last, back to front, with `blend` (p's layout); without, only the geometry.
    void draw_camera(const graph::PassContext& pass, const SceneGeometry& geometry, const PassPipeline& p,
                     bool materials, VkPipeline blend = VK_NULL_HANDLE) const;
    // Every draw into one shadow-map layer, `size` texels across, culling
    // `cull`; MASK materials with `masked` (set 1 their material).
    void draw_shadow(const graph::PassContext& pass, const SceneGeometry& geometry, const PassPipeline& shadow,
                     const PassPipeline& masked, VkCullModeFlags cull, std::uint32_t layer, std::uint32_t size) const;

private:
    const std::vector<Draw>& draws_;
    const MaterialSet* materials_;
    bool has_mask_;  // some draw is alphaMode MASK: the shadow passes draw it with the masked pipeline
    glm::vec3 eye_{0.0f};
};

}  // namespace xilight::render
