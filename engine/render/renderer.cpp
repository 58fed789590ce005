#include "render/renderer.hpp"

#include "lighting/ambient.hpp"
#include "lighting/hemisphere.hpp"
#include "render/frame_uniforms.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace xilight::render {
namespace {

using gpu::check;

RenderSettings checked(RenderSettings s, const gpu::Context& context, std::vector<std::string>& notes) {
    if (s.samples < 1 || s.samples > lighting::max_hemisphere_samples) {
        throw std::invalid_argument("--samples must be between 1 and " +
                                    std::to_string(lighting::max_hemisphere_samples));
    }
    if (s.radius && !(std::isfinite(*s.radius) && *s.radius >= 0.0f)) {
        throw std::invalid_argument("--radius must be a finite number >= 0");
    }
    // NaN fails both comparisons.
    if (s.ambient && !(glm::all(glm::greaterThanEqual(*s.ambient, glm::vec3(0.0f))) &&
                       glm::all(glm::lessThan(*s.ambient, glm::vec3(std::numeric_limits<float>::infinity()))))) {
        throw std::invalid_argument("--ambient must be finite and >= 0");
    }
    const std::uint32_t max_dim = context.max_image_dimension();
    if (s.size.x < 1 || s.size.y < 1 || s.size.x > max_dim || s.size.y > max_dim) {
        throw std::invalid_argument("--size must be between 1x1 and " + std::to_string(max_dim) + "x" +
                                    std::to_string(max_dim) + " on " + context.device_name());
    }
    if (s.shadow_map < 1) throw std::invalid_argument("--shadow-map must be at least 1");
    if (s.shadow_map > max_dim) {
        notes.push_back("shadow map " + std::to_string(s.shadow_map) + " exceeds the device limit; using " +
                        std::to_string(max_dim));
        s.shadow_map = max_dim;
    }
    return s;
}

// make_area_light copies its primitive's triangles in index order.
bool is_emitter_of(const scene::Primitive& primitive, const scene::Light& light, const scene::Scene& scene) {
    if (!scene.materials.at(primitive.material).is_emissive() || primitive.indices.size() != light.triangles.size()) {
        return false;
    }
    for (std::size_t i = 0; i < primitive.indices.size(); ++i)
        if (primitive.vertices[primitive.indices[i]].position != light.triangles[i]) return false;
    return true;
}

// The scene with lights[0] moved to `position`. An area light's emitter
// primitive moves with it; a directional light keeps shining from there
// towards the scene's centre. The bounds stay the file's, so the defaults that
// follow from the scene's size do not change as the light moves.
scene::Scene with_light_at(const scene::Scene& scene, glm::vec3 position) {
    scene::Scene moved = scene;
    scene::Light& light = moved.lights.front();
    const glm::vec3 shift = position - light.position;
    light.position = position;
    for (glm::vec3& corner : light.triangles) corner += shift;
    if (light.type == scene::LightType::directional && position != scene.bounds.center()) {
        light.direction = glm::normalize(scene.bounds.center() - position);
    }
    for (scene::Primitive& primitive : moved.primitives) {
        if (light.type != scene::LightType::area || !is_emitter_of(primitive, scene.lights.front(), scene)) continue;
        for (scene::Vertex& v : primitive.vertices) v.position += shift;
        break;
    }
    return moved;
}

float default_radius(const scene::Scene& scene) {
    const glm::vec3 e = scene.bounds.extent();
    return 0.05f * std::max({e.x, e.y, e.z});
}

}  // namespace

Renderer::Renderer(const gpu::Context& context, const scene::Scene& scene, RenderSettings settings,
                   FrameOutput output, const ShaderCode& shaders)
    : context_(context),
      settings_(checked(settings, context, notes_)),
      moved_light_scene_(settings_.light_position ? std::optional(with_light_at(scene, *settings_.light_position))
                                                  : std::nullopt),
      scene_(moved_light_scene_ ? *moved_light_scene_ : scene),
      output_(std::move(output)),
      radius_(settings_.radius.value_or(default_radius(scene_))),
      ambient_(settings_.ambient.value_or(lighting::default_ambient_irradiance(scene_))),
      light_view_(fit_light_view(scene_, scene_.lights.front(), settings_.shadow_map)),
      buffers_(context, scene_),
      pipelines_(context, settings_.technique, buffers_.has_specular, shaders),
      uniforms_(context, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "frame uniforms") {
    if (scene_.lights.size() > 1) {
        notes_.push_back("the scene has " + std::to_string(scene_.lights.size()) + " lights; only the first ('" +
                         scene_.lights.front().name + "') is rendered");
    }
    if (settings_.technique != Technique::phong && light_view_.unshadowed_vertices > 0) {
        std::size_t vertices = 0;
        for (const auto& prim : scene_.primitives) vertices += prim.vertices.size();
        notes_.push_back("point light '" + scene_.lights.front().name + "': " +
                         std::to_string(light_view_.unshadowed_vertices) + " of " + std::to_string(vertices) +
                         " vertices lie behind it or more than 80 degrees off its shadow map's axis, where its "
                         "light casts no shadow (one map per light; docs/method.md)");
    }
    upload_uniforms();
    if (settings_.technique == Technique::seed) {
        std::vector<glm::vec4> directions;
        for (const glm::vec3& d : lighting::hemisphere_points(settings_.samples)) directions.emplace_back(d, 0.0f);
        hemisphere_.emplace(context, directions.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            "hemisphere samples");
        hemisphere_->upload(std::span<const glm::vec4>(directions));
    }
    compile_frame();
}

Renderer::~Renderer() {
    if (pool_) vkDestroyDescriptorPool(context_.device(), pool_, nullptr);
}

void Renderer::upload_uniforms() {
    const FrameUniforms uniforms = make_frame_uniforms(scene_, light_view_, settings_, ambient_, radius_);
    uniforms_.upload(std::span<const FrameUniforms>(&uniforms, 1));
}

void Renderer::compile_frame() {
    graph_.reset();  // its transients are freed before the new graph allocates its own
    if (!output_.consume) {
        readback_.emplace(context_, VkDeviceSize{settings_.size.x} * settings_.size.y * 4 * sizeof(float),
                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, "readback");
    }
    graph_ = std::make_unique<graph::ExecutableGraph>(context_.graph_device(), build_frame_graph());
    create_descriptors();
}

void Renderer::set_camera(const std::optional<CameraPose>& camera) {
    settings_.camera = camera;
    upload_uniforms();
}

void Renderer::resize(glm::uvec2 size) {
    RenderSettings resized = settings_;
    resized.size = size;
    std::vector<std::string> ignored;
    settings_ = checked(resized, context_, ignored);
    upload_uniforms();  // the projection's aspect ratio
    compile_frame();
}

void Renderer::create_descriptors() {
    const VkDevice device = context_.device();
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 3},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}};
    const VkDescriptorPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                          .maxSets = 3, .poolSizeCount = 4, .pPoolSizes = sizes};
    if (pool_) {
        check(vkResetDescriptorPool(device, pool_, 0), "resetting the descriptor pool");
    } else {
        check(vkCreateDescriptorPool(device, &pool, nullptr, &pool_), "creating the descriptor pool");
    }
    auto allocate = [&](VkDescriptorSetLayout layout) {
        const VkDescriptorSetAllocateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                               .descriptorPool = pool_, .descriptorSetCount = 1,
                                               .pSetLayouts = &layout};
        VkDescriptorSet set = VK_NULL_HANDLE;
        check(vkAllocateDescriptorSets(device, &info, &set), "allocating a descriptor set");
        return set;
    };
    const VkDescriptorBufferInfo ubo{uniforms_.handle(), 0, VK_WHOLE_SIZE};
    std::vector<VkWriteDescriptorSet> writes;
    auto write = [&](VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type,
                     const VkDescriptorImageInfo* image, const VkDescriptorBufferInfo* buffer) {
        writes.push_back({.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = set, .dstBinding = binding,
                          .descriptorCount = 1, .descriptorType = type, .pImageInfo = image, .pBufferInfo = buffer});
    };
    forward_set_ = allocate(pipelines_.forward.set_layout);
    write(forward_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &ubo);
    VkDescriptorImageInfo combined{}, front{}, back{}, storage{};
    VkDescriptorBufferInfo samples{};
    if (settings_.technique != Technique::phong) {
        const VkImageLayout read_only = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL;  // the graph's layout for reads
        combined = {pipelines_.nearest, graph_->view(combined_), read_only};
        front = {pipelines_.nearest, graph_->view(front_faces_), read_only};
        back = {pipelines_.nearest, graph_->view(back_faces_), read_only};
        storage = {VK_NULL_HANDLE, graph_->view(combined_), VK_IMAGE_LAYOUT_GENERAL};
        write(forward_set_, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &combined, nullptr);
        shadow_set_ = allocate(pipelines_.shadow.set_layout);
        write(shadow_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &ubo);
        combine_set_ = allocate(pipelines_.combine.set_layout);
        write(combine_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &ubo);
        write(combine_set_, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &front, nullptr);
        write(combine_set_, 2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &back, nullptr);
        write(combine_set_, 3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &storage, nullptr);
    }
    if (hemisphere_) {
        samples = {hemisphere_->handle(), 0, VK_WHOLE_SIZE};
        write(forward_set_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &samples);
    }
    vkUpdateDescriptorSets(device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void Renderer::draw_shadow(const graph::PassContext& pass, VkCullModeFlags cull) const {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.shadow.pipeline);
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.shadow.layout, 0, 1, &shadow_set_, 0,
                            nullptr);
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = buffers_.vertices.handle();
    vkCmdBindVertexBuffers(pass.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(pass.cmd, buffers_.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    for (const Draw& draw : buffers_.draws) {
        // A double-sided surface has both orientations, so both maps see it.
        vkCmdSetCullMode(pass.cmd, draw.double_sided ? VkCullModeFlags{VK_CULL_MODE_NONE} : cull);
        vkCmdDrawIndexed(pass.cmd, draw.index_count, 1, draw.first_index, 0, 0);
    }
}

void Renderer::draw_forward(const graph::PassContext& pass) const {
    const VkViewport viewport{0, 0, float(pass.render_extent.width), float(pass.render_extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, pass.render_extent};
    vkCmdSetViewport(pass.cmd, 0, 1, &viewport);
    vkCmdSetScissor(pass.cmd, 0, 1, &scissor);
    vkCmdBindPipeline(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.forward.pipeline);
    vkCmdBindDescriptorSets(pass.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.forward.layout, 0, 1, &forward_set_,
                            0, nullptr);
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = buffers_.vertices.handle();
    vkCmdBindVertexBuffers(pass.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(pass.cmd, buffers_.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    for (const Draw& draw : buffers_.draws) {
        vkCmdSetCullMode(pass.cmd, draw.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
        // Emitters often lie in a surface (the Cornell box's light in its
        // ceiling): pull them forward so they win the depth test.
        const bool emitter = draw.material.emission != glm::vec4(0.0f);
        vkCmdSetDepthBias(pass.cmd, emitter ? -4.0f : 0.0f, 0.0f, emitter ? -4.0f : 0.0f);
        vkCmdPushConstants(pass.cmd, pipelines_.forward.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(MaterialConstants), &draw.material);
        vkCmdDrawIndexed(pass.cmd, draw.index_count, 1, draw.first_index, 0, 0);
    }
}

FrameResult Renderer::render(std::uint32_t executions) {
    if (!readback_) throw std::logic_error("Renderer::render() needs the readback output");
    std::vector<std::vector<double>> per_pass;
    std::vector<std::string> names;
    FrameResult result;
    context_.submit_and_wait([&](VkCommandBuffer cmd) { graph_->record(cmd); }, std::max(executions, std::uint32_t{1}), [&] {
        const auto timings = graph_->timings();
        per_pass.resize(timings.size());
        names.resize(timings.size());
        double total = 0.0;
        for (std::size_t i = 0; i < timings.size(); ++i) {
            per_pass[i].push_back(timings[i].milliseconds);
            names[i] = timings[i].pass;
            total += timings[i].milliseconds;
        }
        if (!timings.empty()) result.frame_ms.push_back(total);
    });
    for (std::size_t i = 0; i < per_pass.size(); ++i) {
        std::vector<double>& ms = per_pass[i];
        std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
        result.pass_ms.push_back({names[i], ms[ms.size() / 2]});
    }
    result.size = settings_.size;
    result.rgba.resize(std::size_t{settings_.size.x} * settings_.size.y * 4);
    std::memcpy(result.rgba.data(), readback_->mapped(), result.rgba.size() * sizeof(float));
    return result;
}

}  // namespace xilight::render
