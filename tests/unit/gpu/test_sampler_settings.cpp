#include "gpu/sampler_settings.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace xilight::gpu {
namespace {

constexpr int unset = -1;
constexpr int nearest = 9728, linear = 9729;
constexpr int nearest_mipmap_nearest = 9984, linear_mipmap_nearest = 9985, nearest_mipmap_linear = 9986,
              linear_mipmap_linear = 9987;
constexpr int clamp_to_edge = 33071, mirrored_repeat = 33648, repeat = 10497;

TEST(SamplerSettingsFromGltf, UnsetPropertiesGetTrilinearRepeat) {
    const SamplerSettings s = sampler_settings_from_gltf(unset, unset, unset, unset);
    EXPECT_EQ(s.mag_filter, VK_FILTER_LINEAR);
    EXPECT_EQ(s.min_filter, VK_FILTER_LINEAR);
    EXPECT_TRUE(s.mipmaps);
    EXPECT_EQ(s.mipmap_mode, VK_SAMPLER_MIPMAP_MODE_LINEAR);
    EXPECT_EQ(s.wrap_u, VK_SAMPLER_ADDRESS_MODE_REPEAT);
    EXPECT_EQ(s.wrap_v, VK_SAMPLER_ADDRESS_MODE_REPEAT);
    EXPECT_EQ(s, SamplerSettings{}) << "the struct's defaults are the glTF viewers' defaults";
}

TEST(SamplerSettingsFromGltf, MagFilter) {
    EXPECT_EQ(sampler_settings_from_gltf(nearest, unset, unset, unset).mag_filter, VK_FILTER_NEAREST);
    EXPECT_EQ(sampler_settings_from_gltf(linear, unset, unset, unset).mag_filter, VK_FILTER_LINEAR);
}

TEST(SamplerSettingsFromGltf, MinFilterWithoutMipmaps) {
    const SamplerSettings n = sampler_settings_from_gltf(unset, nearest, unset, unset);
    EXPECT_EQ(n.min_filter, VK_FILTER_NEAREST);
    EXPECT_FALSE(n.mipmaps);
    EXPECT_EQ(n.mipmap_mode, VK_SAMPLER_MIPMAP_MODE_NEAREST);
    const SamplerSettings l = sampler_settings_from_gltf(unset, linear, unset, unset);
    EXPECT_EQ(l.min_filter, VK_FILTER_LINEAR);
    EXPECT_FALSE(l.mipmaps);
    EXPECT_EQ(l.mipmap_mode, VK_SAMPLER_MIPMAP_MODE_NEAREST);
}

TEST(SamplerSettingsFromGltf, MinFilterMipmapModes) {
    struct Case {
        int gltf;
        VkFilter filter;
        VkSamplerMipmapMode mode;
    };
    for (const Case& c : {Case{nearest_mipmap_nearest, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST},
                          Case{linear_mipmap_nearest, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST},
                          Case{nearest_mipmap_linear, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_LINEAR},
                          Case{linear_mipmap_linear, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR}}) {
        const SamplerSettings s = sampler_settings_from_gltf(unset, c.gltf, unset, unset);
        EXPECT_EQ(s.min_filter, c.filter) << "minFilter " << c.gltf;
        EXPECT_TRUE(s.mipmaps) << "minFilter " << c.gltf;
        EXPECT_EQ(s.mipmap_mode, c.mode) << "minFilter " << c.gltf;
        EXPECT_EQ(s.mag_filter, VK_FILTER_LINEAR) << "minFilter " << c.gltf << " leaves magFilter alone";
    }
}

TEST(SamplerSettingsFromGltf, WrapModesPerAxis) {
    struct Case {
        int gltf;
        VkSamplerAddressMode mode;
    };
    for (const Case& c : {Case{clamp_to_edge, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE},
                          Case{mirrored_repeat, VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT},
                          Case{repeat, VK_SAMPLER_ADDRESS_MODE_REPEAT}}) {
        const SamplerSettings s = sampler_settings_from_gltf(unset, unset, c.gltf, unset);
        EXPECT_EQ(s.wrap_u, c.mode) << "wrapS " << c.gltf;
        EXPECT_EQ(s.wrap_v, VK_SAMPLER_ADDRESS_MODE_REPEAT) << "wrapS " << c.gltf << " leaves wrapT alone";
        const SamplerSettings t = sampler_settings_from_gltf(unset, unset, unset, c.gltf);
        EXPECT_EQ(t.wrap_v, c.mode) << "wrapT " << c.gltf;
        EXPECT_EQ(t.wrap_u, VK_SAMPLER_ADDRESS_MODE_REPEAT) << "wrapT " << c.gltf << " leaves wrapS alone";
    }
    const SamplerSettings both = sampler_settings_from_gltf(unset, unset, clamp_to_edge, mirrored_repeat);
    EXPECT_EQ(both.wrap_u, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    EXPECT_EQ(both.wrap_v, VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT);
}

TEST(SamplerSettingsFromGltf, AllPropertiesTogether) {
    const SamplerSettings s = sampler_settings_from_gltf(nearest, linear_mipmap_nearest, mirrored_repeat, clamp_to_edge);
    const SamplerSettings expected{.mag_filter = VK_FILTER_NEAREST,
                                   .min_filter = VK_FILTER_LINEAR,
                                   .mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                   .mipmaps = true,
                                   .wrap_u = VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT,
                                   .wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
    EXPECT_EQ(s, expected);
    EXPECT_FALSE(s == SamplerSettings{});
}

void expect_refused(int mag, int min, int wrap_s, int wrap_t, const std::string& property, const std::string& value) {
    try {
        sampler_settings_from_gltf(mag, min, wrap_s, wrap_t);
        ADD_FAILURE() << property << " " << value << " was accepted";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(property), std::string::npos) << message;
        EXPECT_NE(message.find(value), std::string::npos) << message;
    }
}

TEST(SamplerSettingsFromGltf, ValuesOutsideTheSpecThrowNamingPropertyAndValue) {
    expect_refused(linear_mipmap_linear, unset, unset, unset, "magFilter", "9987");  // a minFilter-only value
    expect_refused(0, unset, unset, unset, "magFilter", "0");
    expect_refused(unset, 9983, unset, unset, "minFilter", "9983");
    expect_refused(unset, 9988, unset, unset, "minFilter", "9988");
    expect_refused(unset, unset, 33072, unset, "wrapS", "33072");
    expect_refused(unset, unset, unset, -2, "wrapT", "-2");
    expect_refused(unset, unset, unset, nearest, "wrapT", "9728");
}

}  // namespace
}  // namespace xilight::gpu
