// Descriptor-set layouts derived from the uses a pass declares with a
// binding number: the descriptor type and shader stages come from the usage,
// so the engine does not repeat the usage table by hand.
#include "frame.hpp"

#include <gtest/gtest.h>


namespace xilight::graph {
namespace {

using testing::nothing;

// Any non-null handle will do: compiling never calls Vulkan.
const VkSampler fake_sampler = reinterpret_cast<VkSampler>(std::uintptr_t{0x5a});

struct Binding {
    std::uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
    friend bool operator==(const Binding&, const Binding&) = default;
};

std::vector<Binding> simplified(const std::vector<VkDescriptorSetLayoutBinding>& bindings) {
    std::vector<Binding> out;
    for (const auto& b : bindings) {
        EXPECT_EQ(b.descriptorCount, 1u);
        EXPECT_EQ(b.pImmutableSamplers, nullptr);
        out.push_back({b.binding, b.descriptorType, b.stageFlags});
    }
    return out;
}

void PrintTo(const Binding& b, std::ostream* os) {
    *os << "{binding " << b.binding << ", type " << b.type << ", stages " << b.stages << "}";
}

TEST(Descriptors, TypesAndStagesComeFromTheUsage) {
    Graph g;
    ImageHandle albedo = g.import_image({.desc = {"albedo", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    ImageHandle height = g.import_image({.desc = {"height", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    ImageHandle splat = g.create_image({"splat", VK_FORMAT_R32_SFLOAT, {8, 8}});
    BufferHandle camera = g.import_buffer({.desc = {"camera", 256}});
    BufferHandle lights = g.import_buffer({.desc = {"lights", 256}});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        b.read(camera, Usage::uniform_read, {.binding = 0});
        b.read(albedo, Usage::sampled_fragment, {.binding = 1, .sampler = fake_sampler});
        b.read(height, Usage::sampled_vertex, {.binding = 2});  // no sampler: a sampled image
        b.read(lights, Usage::storage_read_fragment, {.binding = 3});
        splat = b.write(splat, Usage::storage_write_fragment, {.binding = 5});
        out = b.color_attachment(out);  // attachments are not descriptors
    }, nothing);
    EXPECT_EQ(simplified(g.set_layout_bindings("draw")),
              (std::vector<Binding>{
                  {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                  {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {2, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, VK_SHADER_STAGE_VERTEX_BIT},
                  {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_FRAGMENT_BIT},
              }));
    EXPECT_TRUE(validate(g).empty());
}

TEST(Descriptors, ComputePassesAndCustomUsages) {
    Graph g;
    BufferHandle params = g.import_buffer({.desc = {"params", 64}});
    ImageHandle source = g.import_image({.desc = {"source", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    ImageHandle target = g.import_image({.desc = {"target", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    const UsageInfo fetch{.name = "fetch", .stages = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                          .access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, .layout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL,
                          .image_usage = VK_IMAGE_USAGE_SAMPLED_BIT};
    g.add_pass("blur", PassKind::compute, [&](PassBuilder& b) {
        b.read(params, Usage::uniform_read_compute, {.binding = 2});
        b.access(source, fetch, {.binding = 0, .sampler = fake_sampler});
        target = b.write(target, Usage::storage_read_write_compute, {.binding = 1});
    }, nothing);
    g.add_pass("unbound", PassKind::compute, [&](PassBuilder& b) {
        b.read(target, Usage::storage_read_compute);
        b.set_side_effects();
    }, nothing);
    // In declaration order, as the uses were declared.
    EXPECT_EQ(simplified(g.set_layout_bindings("blur")),
              (std::vector<Binding>{{2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                                    {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}}));
    EXPECT_TRUE(g.set_layout_bindings("unbound").empty());
    try {
        g.set_layout_bindings("nope");
        FAIL() << "an unknown pass has no layout";
    } catch (const GraphError& e) {
        EXPECT_STREQ(e.what(), "set_layout_bindings: the graph has no pass 'nope'");
    }
}

// Passes of the same name (an engine's own repeats) are told apart by the
// handle add_pass returns; a handle of another graph is refused.
TEST(Descriptors, AddPassReturnsTheHandleThatFindsThePassItAdded) {
    Graph g;
    BufferHandle params = g.import_buffer({.desc = {"params", 64}});
    BufferHandle data = g.import_buffer({.desc = {"data", 64}});
    const PassHandle first = g.add_pass("step", PassKind::compute, [&](PassBuilder& b) {
        data = b.write(data, Usage::storage_read_write_compute, {.binding = 0});
    }, nothing);
    const PassHandle second = g.add_pass("step", PassKind::compute, [&](PassBuilder& b) {
        b.read(params, Usage::uniform_read_compute, {.binding = 3});
        data = b.write(data, Usage::storage_read_write_compute, {.binding = 1});
    }, nothing);
    EXPECT_EQ(first.index, 0u);
    EXPECT_EQ(second.index, 1u);
    EXPECT_EQ(simplified(g.set_layout_bindings(first)),
              (std::vector<Binding>{{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}));
    EXPECT_EQ(simplified(g.set_layout_bindings(second)),
              (std::vector<Binding>{{3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}));
    Graph other;
    for (const PassHandle foreign : {PassHandle{0, other.id()}, PassHandle{7, g.id()}, PassHandle{}}) {
        try {
            g.set_layout_bindings(foreign);
            FAIL() << "pass " << foreign.index << " of graph " << foreign.graph << " is not one of g's";
        } catch (const GraphError& e) {
            EXPECT_STREQ(e.what(), "set_layout_bindings: not a pass of this graph");
        }
    }
}

TEST(Descriptors, ABindingNumberNamesOneUseOfThePass) {
    Graph g;
    ImageHandle a = g.import_image({.desc = {"a", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    ImageHandle b = g.import_image({.desc = {"b", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    g.add_pass("first", PassKind::compute, [&](PassBuilder& p) {
        p.read(a, Usage::sampled_compute, {.binding = 0});
        b = p.write(b, Usage::storage_write_compute, {.binding = 0});
    }, nothing);
    // Another pass has a set of its own: binding 0 again is fine there.
    g.add_pass("second", PassKind::compute, [&](PassBuilder& p) {
        p.read(b, Usage::sampled_compute, {.binding = 0});
        p.set_side_effects();
    }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'first': binding 0 is declared twice"});
}

TEST(Descriptors, UsesThatAreNotDescriptorsTakeNoBinding) {
    Graph g;
    ImageHandle staging = g.import_image({.desc = {"staging", VK_FORMAT_R32_SFLOAT, {8, 8}}});
    BufferHandle vertices = g.import_buffer({.desc = {"vertices", 256}});
    BufferHandle args = g.import_buffer({.desc = {"args", 64}});
    ImageHandle out = g.import_image({.desc = {"out", VK_FORMAT_R8G8B8A8_UNORM, {8, 8}}});
    g.add_pass("copy", PassKind::transfer,
               [&](PassBuilder& b) { staging = b.write(staging, Usage::transfer_dst, {.binding = 0}); }, nothing);
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        b.read(vertices, Usage::vertex_input, {.binding = 0});
        b.read(args, Usage::indirect_read, {.binding = 1});
        out = b.color_attachment(out);
    }, nothing);
    EXPECT_EQ(validate(g), (std::vector<std::string>{
                               "pass 'copy': transfer_dst of image 'staging' is not bound through a descriptor, so it "
                               "takes no binding",
                               "pass 'draw': vertex_input of buffer 'vertices' is not bound through a descriptor, so "
                               "it takes no binding",
                               "pass 'draw': indirect_read of buffer 'args' is not bound through a descriptor, so it "
                               "takes no binding"}));
}

TEST(Descriptors, DescriptorTypeAndShaderStagesOfAUsage) {
    EXPECT_EQ(descriptor_type(usage_info(Usage::sampled_compute), true, false), VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE);
    EXPECT_EQ(descriptor_type(usage_info(Usage::sampled_compute), true, true), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
    EXPECT_EQ(descriptor_type(usage_info(Usage::storage_read_compute), false, false), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    EXPECT_EQ(descriptor_type(usage_info(Usage::storage_read_compute), true, false), VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    EXPECT_EQ(descriptor_type(usage_info(Usage::uniform_read), false, false), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
    EXPECT_EQ(descriptor_type(usage_info(Usage::color_attachment), true, false), VK_DESCRIPTOR_TYPE_MAX_ENUM);
    EXPECT_EQ(descriptor_type(usage_info(Usage::transfer_src), false, false), VK_DESCRIPTOR_TYPE_MAX_ENUM);
    EXPECT_EQ(shader_stages(VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT),
              VkShaderStageFlags{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_COMPUTE_BIT});
    EXPECT_EQ(shader_stages(VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT), 0u);
}

TEST(Descriptors, BindingsArePartOfTheSignature) {
    auto with = [](std::uint32_t binding, VkSampler sampler) {
        Graph g;
        ImageHandle img = g.import_image({.desc = {"img", VK_FORMAT_R32_SFLOAT, {8, 8}}});
        g.add_pass("p", PassKind::compute, [&](PassBuilder& b) {
            b.read(img, Usage::sampled_compute, {.binding = binding, .sampler = sampler});
            b.set_side_effects();
        }, nothing);
        return g.signature();
    };
    EXPECT_EQ(with(0, fake_sampler), with(0, fake_sampler));
    EXPECT_NE(with(0, fake_sampler), with(1, fake_sampler));
    EXPECT_NE(with(0, fake_sampler), with(0, VK_NULL_HANDLE)) << "the descriptor type changes";
}

}  // namespace
}  // namespace xilight::graph
