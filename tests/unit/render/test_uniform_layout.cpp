// The C++ structs the renderer uploads and the blocks the shaders declare
// must lay out alike. The shaders' offsets are read from the built-in SPIR-V
// itself (OpMemberDecorate Offset), the code the device runs, and compared
// member by member with the C++ struct's offsetof, GPU-free.
#include "render/frame/probe_uniforms.hpp"
#include "render/frame_uniforms.hpp"
#include "render/gi_status.hpp"
#include "render/material_set.hpp"
#include "render/pipelines.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace xilight::render {
namespace {

using shaders::Variant;

struct Member {
    std::string name;
    std::uint32_t offset;
    friend bool operator==(const Member&, const Member&) = default;
};

void PrintTo(const Member& m, std::ostream* os) { *os << m.name << " at " << m.offset; }

// A literal string of SPIR-V: UTF-8, NUL-terminated, packed four bytes to a word.
std::string literal(const std::uint32_t* words, std::size_t count) {
    std::string text;
    for (std::size_t w = 0; w < count; ++w) {
        for (int b = 0; b < 4; ++b) {
            const char c = static_cast<char>((words[w] >> (8 * b)) & 0xFF);
            if (c == '\0') return text;
            text += c;
        }
    }
    return text;
}

// The members of the struct type called `type` in `spirv`, in declaration order.
std::vector<Member> members_of(const std::vector<std::uint32_t>& spirv, const std::string& type) {
    constexpr std::uint32_t op_name = 5, op_member_name = 6, op_member_decorate = 72, decoration_offset = 35;
    std::map<std::uint32_t, std::string> names;                          // id -> name
    std::map<std::uint32_t, std::map<std::uint32_t, std::string>> member_names;  // id -> member -> name
    std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> offsets;     // id -> member -> offset
    for (std::size_t at = 5; at < spirv.size();) {
        const std::uint32_t opcode = spirv[at] & 0xFFFFu, length = spirv[at] >> 16;
        if (length == 0 || at + length > spirv.size()) break;
        const std::uint32_t* operands = &spirv[at + 1];
        if (opcode == op_name) names[operands[0]] = literal(operands + 1, length - 2);
        if (opcode == op_member_name) member_names[operands[0]][operands[1]] = literal(operands + 2, length - 3);
        if (opcode == op_member_decorate && operands[2] == decoration_offset) offsets[operands[0]][operands[1]] = operands[3];
        at += length;
    }
    std::vector<Member> result;
    for (const auto& [id, name] : names) {
        if (name != type || !offsets.contains(id)) continue;
        for (const auto& [member, offset] : offsets[id]) result.push_back({member_names[id][member], offset});
        return result;
    }
    ADD_FAILURE() << "no struct '" << type << "' with offsets in the SPIR-V";
    return result;
}

#define MEMBER(type, name) Member{#name, static_cast<std::uint32_t>(offsetof(type, name))}

TEST(UniformLayout, TheFrameBlockAndItsLightsLayOutInCppAsTheShadersDeclareThem) {
    const std::vector<std::uint32_t>& forward = ShaderCode::built_in()[Variant::forward_frag_soft_probes];
    EXPECT_EQ(members_of(forward, "Frame"),
              (std::vector<Member>{MEMBER(FrameUniforms, camera_view_proj), MEMBER(FrameUniforms, light_views),
                                   MEMBER(FrameUniforms, layer_eye), MEMBER(FrameUniforms, camera_position),
                                   MEMBER(FrameUniforms, camera_forward), MEMBER(FrameUniforms, ambient),
                                   MEMBER(FrameUniforms, seed), MEMBER(FrameUniforms, counts),
                                   MEMBER(FrameUniforms, lights), MEMBER(FrameUniforms, emitter)}));
    EXPECT_EQ(members_of(forward, "Light"),
              (std::vector<Member>{MEMBER(LightUniforms, proj), MEMBER(LightUniforms, position),
                                   MEMBER(LightUniforms, direction), MEMBER(LightUniforms, color),
                                   MEMBER(LightUniforms, cones), MEMBER(LightUniforms, shadow),
                                   MEMBER(LightUniforms, layers), MEMBER(LightUniforms, emitter)}));
}

TEST(UniformLayout, TheProbesBlockLaysOutInCppAsTheShadersDeclareIt) {
    const std::vector<Member> expected{MEMBER(ProbeUniforms, sky), MEMBER(ProbeUniforms, origin),
                                       MEMBER(ProbeUniforms, spacing), MEMBER(ProbeUniforms, counts),
                                       MEMBER(ProbeUniforms, atlas), MEMBER(ProbeUniforms, atlas_size),
                                       MEMBER(ProbeUniforms, convergence), MEMBER(ProbeUniforms, image_size)};
    // The forward pass's upsampling and the probes' own passes read the same block.
    EXPECT_EQ(members_of(ShaderCode::built_in()[Variant::forward_frag_soft_probes], "ProbeGrid"), expected);
    EXPECT_EQ(members_of(ShaderCode::built_in()[Variant::gi_check_comp], "ProbeGrid"), expected);
}

TEST(UniformLayout, TheMaterialBlockLaysOutInCppAsTheShadersDeclareIt) {
    EXPECT_EQ(members_of(ShaderCode::built_in()[Variant::forward_frag_soft], "MaterialBlock"),
              (std::vector<Member>{MEMBER(MaterialBlock, base_color), MEMBER(MaterialBlock, emission),
                                   MEMBER(MaterialBlock, factors), MEMBER(MaterialBlock, alpha),
                                   MEMBER(MaterialBlock, flags), MEMBER(MaterialBlock, clearcoat),
                                   MEMBER(MaterialBlock, specular), MEMBER(MaterialBlock, sheen),
                                   MEMBER(MaterialBlock, transform)}));
}

TEST(UniformLayout, TheProbeStatusLaysOutInCppAsTheShadersDeclareIt) {
    EXPECT_EQ(members_of(ShaderCode::built_in()[Variant::gi_check_comp], "Status"),
              (std::vector<Member>{MEMBER(GiStatus, max_change), MEMBER(GiStatus, max_value),
                                   MEMBER(GiStatus, previous_max), MEMBER(GiStatus, updates),
                                   MEMBER(GiStatus, converged), MEMBER(GiStatus, last_change),
                                   MEMBER(GiStatus, ratio), MEMBER(GiStatus, extrapolation),
                                   MEMBER(GiStatus, relight_groups), MEMBER(GiStatus, blend_groups)}));
    EXPECT_EQ(offsetof(GiStatus, relight_groups), relight_groups_offset);
    EXPECT_EQ(offsetof(GiStatus, blend_groups), blend_groups_offset);
}

}  // namespace
}  // namespace xilight::render
