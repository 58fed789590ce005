// Image types (2D arrays, cube maps, 3D images), mip counts, multisampling
// and resolves: what a description may say, and what uses each type allows.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

namespace xilight::graph {
namespace {

using testing::nothing;

constexpr VkFormat rgba8 = VK_FORMAT_R8G8B8A8_UNORM;

// The description problems of one image, which no pass needs to be declared for.
std::vector<std::string> problems_of(const ImageDesc& desc) {
    Graph g;
    g.create_image(desc);
    return validate(g);
}

TEST(ImageTypes, ValidDescriptionsOfEveryType) {
    EXPECT_TRUE(problems_of({.name = "array", .format = rgba8, .extent = {16, 8}, .mip_levels = 5, .array_layers = 3}).empty());
    EXPECT_TRUE(problems_of({.name = "cube", .format = rgba8, .extent = {16, 16}, .array_layers = 6,
                             .type = ImageType::cube}).empty());
    EXPECT_TRUE(problems_of({.name = "cubes", .format = rgba8, .extent = {16, 16}, .array_layers = 12,
                             .type = ImageType::cube}).empty());
    // A 3D image's mip chain follows its largest dimension, depth included.
    EXPECT_TRUE(problems_of({.name = "volume", .format = rgba8, .extent = {4, 4}, .mip_levels = 6,
                             .type = ImageType::image_3d, .depth = 32}).empty());
    EXPECT_TRUE(problems_of({.name = "msaa", .format = rgba8, .extent = {16, 16}, .samples = VK_SAMPLE_COUNT_4_BIT}).empty());
}

// A shader declares the view's type (sampler2D, sampler2DArray, samplerCube):
// the whole image keeps its type, part of it is 2D or a 2D array, and an
// image_2d_array stays an array with one layer, for shaders that take a
// count of layers.
TEST(ImageTypes, EachPartOfAnImageIsViewedAsTheTypeItsShaderDeclares) {
    const ImageDesc flat{.name = "flat", .format = rgba8, .extent = {8, 8}};
    const ImageDesc array{.name = "array", .format = rgba8, .extent = {8, 8}, .array_layers = 6};
    const ImageDesc one{.name = "one", .format = rgba8, .extent = {8, 8}, .type = ImageType::image_2d_array};
    const ImageDesc cube{.name = "cube", .format = rgba8, .extent = {8, 8}, .array_layers = 6, .type = ImageType::cube};
    const ImageDesc cubes{.name = "cubes", .format = rgba8, .extent = {8, 8}, .array_layers = 12, .type = ImageType::cube};
    const ImageDesc volume{.name = "volume", .format = rgba8, .extent = {8, 8}, .type = ImageType::image_3d, .depth = 8};
    EXPECT_EQ(view_type(flat, {}), VK_IMAGE_VIEW_TYPE_2D);
    EXPECT_EQ(view_type(array, {}), VK_IMAGE_VIEW_TYPE_2D_ARRAY);
    EXPECT_EQ(view_type(array, Subresources::layer(2)), VK_IMAGE_VIEW_TYPE_2D);
    EXPECT_EQ(view_type(array, {0, all_remaining, 2, 3}), VK_IMAGE_VIEW_TYPE_2D_ARRAY);
    EXPECT_EQ(view_type(one, {}), VK_IMAGE_VIEW_TYPE_2D_ARRAY);
    EXPECT_EQ(view_type(one, Subresources::layer(0)), VK_IMAGE_VIEW_TYPE_2D_ARRAY);
    EXPECT_EQ(view_type(cube, {}), VK_IMAGE_VIEW_TYPE_CUBE);
    EXPECT_EQ(view_type(cube, Subresources::layer(4)), VK_IMAGE_VIEW_TYPE_2D);
    EXPECT_EQ(view_type(cubes, {}), VK_IMAGE_VIEW_TYPE_CUBE_ARRAY);
    EXPECT_EQ(view_type(volume, {}), VK_IMAGE_VIEW_TYPE_3D);
    EXPECT_TRUE(problems_of(one).empty());
    EXPECT_TRUE(problems_of({.name = "arrays", .format = rgba8, .extent = {8, 8}, .array_layers = 4,
                             .samples = VK_SAMPLE_COUNT_4_BIT, .type = ImageType::image_2d_array}).empty());
}

TEST(ImageTypes, CubeMapsHaveSquareFacesInMultiplesOfSixLayers) {
    EXPECT_EQ(problems_of({.name = "c", .format = rgba8, .extent = {16, 8}, .array_layers = 5, .type = ImageType::cube,
                           .depth = 2}),
              (std::vector<std::string>{"image 'c' is a cube map but its layers are not a multiple of 6",
                                        "image 'c' is a cube map but its extent is not square",
                                        "image 'c' is a cube map but has a depth of 2"}));
}

TEST(ImageTypes, DepthBelongsTo3DImagesAndLayersToTheOthers) {
    EXPECT_EQ(problems_of({.name = "v", .format = rgba8, .extent = {8, 8}, .array_layers = 2,
                           .type = ImageType::image_3d, .depth = 8}),
              std::vector<std::string>{"image 'v' is 3D and cannot have array layers"});
    EXPECT_EQ(problems_of({.name = "f", .format = rgba8, .extent = {8, 8}, .depth = 4}),
              std::vector<std::string>{"image 'f' is 2D but has a depth of 4"});
    EXPECT_EQ(problems_of({.name = "flat", .format = rgba8, .extent = {8, 8}, .type = ImageType::image_3d, .depth = 0}),
              std::vector<std::string>{"image 'flat' has an empty extent"});
}

TEST(ImageTypes, MipLevelsAreBoundedByTheExtent) {
    EXPECT_EQ(problems_of({.name = "x", .format = rgba8, .extent = {64, 33}, .mip_levels = 8}),
              std::vector<std::string>{"image 'x' has 8 mip levels; its extent allows at most 7"});
    EXPECT_EQ(problems_of({.name = "v", .format = rgba8, .extent = {4, 4}, .mip_levels = 7, .type = ImageType::image_3d,
                           .depth = 32}),
              std::vector<std::string>{"image 'v' has 7 mip levels; its extent allows at most 6"});
    EXPECT_EQ(problems_of({.name = "z", .format = rgba8, .extent = {4, 4}, .mip_levels = 0}),
              std::vector<std::string>{"image 'z' has 0 mip levels or layers"});
}

TEST(ImageTypes, MultisampledImagesAre2DWithOneLevel) {
    EXPECT_EQ(problems_of({.name = "m", .format = rgba8, .extent = {16, 16}, .mip_levels = 2,
                           .samples = VK_SAMPLE_COUNT_4_BIT}),
              std::vector<std::string>{"image 'm' is multisampled, so it must be 2D with one mip level"});
    EXPECT_EQ(problems_of({.name = "mc", .format = rgba8, .extent = {16, 16}, .array_layers = 6,
                           .samples = VK_SAMPLE_COUNT_4_BIT, .type = ImageType::cube}),
              std::vector<std::string>{"image 'mc' is multisampled, so it must be 2D with one mip level"});
}

TEST(ImageTypes, A3DImageIsNeverAnAttachmentAndHasOneLayer) {
    Graph g;
    ImageHandle volume = g.import_image({.desc = {.name = "volume", .format = rgba8, .extent = {8, 8},
                                                  .type = ImageType::image_3d, .depth = 8}});
    EXPECT_EQ(layer_count(g.resources()[volume.index].image), 1u);
    g.add_pass("draw_into_volume", PassKind::graphics,
               [&](PassBuilder& b) { volume = b.color_attachment(volume); }, nothing);
    g.add_pass("slice", PassKind::compute, [&](PassBuilder& b) {
        b.read(volume, Usage::sampled_compute, {.range = Subresources::layer(3)});  // slices are not layers
        b.set_side_effects();
    }, nothing);
    EXPECT_EQ(validate(g), (std::vector<std::string>{
                               "pass 'draw_into_volume': image 'volume' is 3D and cannot be an attachment (render "
                               "into a 2D array)",
                               "pass 'slice': uses mip levels or layers of image 'volume' that it does not have"}));
}

TEST(ImageTypes, MultisampledImagesAreNotStorageImages) {
    Graph g;
    ImageHandle msaa = g.import_image({.desc = {.name = "msaa", .format = rgba8, .extent = {8, 8},
                                                .samples = VK_SAMPLE_COUNT_4_BIT}});
    g.add_pass("scatter", PassKind::compute,
               [&](PassBuilder& b) { msaa = b.write(msaa, Usage::storage_write_compute); }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'scatter': storage_write_compute of image 'msaa': "
                                                    "multisampled images are not storage images here"});
}

struct ResolveGraph {
    Graph graph;
    ImageHandle msaa, target, depth;
};

ResolveGraph resolve_graph(VkSampleCountFlagBits target_samples, VkFormat target_format) {
    ResolveGraph r;
    r.msaa = r.graph.create_image({.name = "msaa", .format = rgba8, .extent = {64, 64}, .samples = VK_SAMPLE_COUNT_4_BIT});
    r.target = r.graph.import_image({.desc = {.name = "target", .format = target_format, .extent = {64, 64},
                                              .samples = target_samples},
                                     .final = state_after(Usage::transfer_src)});
    return r;
}

TEST(Resolve, AMultisampledColourAttachmentResolvesIntoASingleSampledImage) {
    ResolveGraph r = resolve_graph(VK_SAMPLE_COUNT_1_BIT, rgba8);
    r.graph.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        r.msaa = b.color_attachment(r.msaa, {.store = VK_ATTACHMENT_STORE_OP_DONT_CARE});
        r.target = b.resolve_attachment(r.target, r.msaa);
    }, nothing);
    const CompiledPlan plan = compile(r.graph, testing::fake_device());
    // The resolve writes (without reading) at colour output, like the
    // attachment it reads from.
    EXPECT_EQ(barrier_plan_text(r.graph, plan),
              "pass 'draw' (graphics)\n"
              "  image 'msaa' UNDEFINED -> ATTACHMENT_OPTIMAL | src COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE"
              " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_READ|COLOR_ATTACHMENT_WRITE\n"
              "  image 'target' UNDEFINED -> ATTACHMENT_OPTIMAL | src NONE NONE"
              " | dst COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE\n"
              "after the graph\n"
              "  image 'target' ATTACHMENT_OPTIMAL -> TRANSFER_SRC_OPTIMAL"
              " | src COLOR_ATTACHMENT_OUTPUT COLOR_ATTACHMENT_WRITE | dst ALL_TRANSFER TRANSFER_READ\n");
    const Use& resolve = r.graph.passes()[0].uses[1];
    EXPECT_EQ(resolve.resolve_source, r.msaa.index);
    EXPECT_EQ(resolve.resolve_mode, VK_RESOLVE_MODE_AVERAGE_BIT);
    EXPECT_FALSE(resolve.reads_previous()) << "a resolve overwrites its target";
}

TEST(Resolve, TheSourceMustBeAMultisampledColourAttachmentOfThePassInTheSameFormat) {
    ResolveGraph r = resolve_graph(VK_SAMPLE_COUNT_4_BIT, VK_FORMAT_B8G8R8A8_UNORM);
    ImageHandle plain = r.graph.create_image({"plain", rgba8, {64, 64}});
    ImageHandle other = r.graph.import_image({.desc = {"other", rgba8, {64, 64}}});
    r.graph.add_pass("mismatch", PassKind::graphics, [&](PassBuilder& b) {
        r.msaa = b.color_attachment(r.msaa);
        r.target = b.resolve_attachment(r.target, r.msaa);
    }, nothing);
    r.graph.add_pass("not_attached", PassKind::graphics, [&](PassBuilder& b) {
        plain = b.color_attachment(plain);
        other = b.resolve_attachment(other, r.msaa);  // msaa is not an attachment of this pass
    }, nothing);
    EXPECT_EQ(validate(r.graph), (std::vector<std::string>{
                                     "pass 'mismatch': resolves image 'msaa' into image 'target': the source must be "
                                     "multisampled, the target not, and their formats equal",
                                     "pass 'not_attached': resolves into image 'other' from an image that is not a "
                                     "colour attachment of the pass"}));
}

TEST(Resolve, AttachmentsOfOnePassShareASampleCount) {
    Graph g;
    ImageHandle msaa = g.create_image({.name = "msaa", .format = rgba8, .extent = {64, 64}, .samples = VK_SAMPLE_COUNT_4_BIT});
    ImageHandle depth = g.create_image({"depth", VK_FORMAT_D32_SFLOAT, {64, 64}});
    g.add_pass("draw", PassKind::graphics, [&](PassBuilder& b) {
        msaa = b.color_attachment(msaa);
        depth = b.depth_attachment(depth);
        b.set_side_effects();
    }, nothing);
    EXPECT_EQ(validate(g), std::vector<std::string>{"pass 'draw': attachment image 'depth' has a different sample count "
                                                    "from the pass's other attachments"});
}

}  // namespace
}  // namespace xilight::graph
