// glTF's primitive modes: which are drawn, and triangle strips and fans as
// the triangle list the renderer draws.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace xilight::scene {

// glTF's mode values (those of OpenGL).
enum class PrimitiveMode : int {
    points = 0,
    lines = 1,
    line_loop = 2,
    line_strip = 3,
    triangles = 4,
    triangle_strip = 5,
    triangle_fan = 6,
};

// The mode a glTF mode value names; none for a value glTF does not define.
std::optional<PrimitiveMode> primitive_mode(int value);

// "points", "triangle strip", ... for messages.
std::string_view mode_name(PrimitiveMode mode);

// Points and lines have no area to shade or to cast a shadow: they are not drawn.
inline bool has_triangles(PrimitiveMode mode) {
    return mode == PrimitiveMode::triangles || mode == PrimitiveMode::triangle_strip ||
           mode == PrimitiveMode::triangle_fan;
}

// The triangle list of a triangle mode's vertex sequence, three indices per
// triangle, each wound as glTF (and Vulkan) wind it: a strip's triangle i is
// (i, i+1, i+2), its odd ones turned back to counter-clockwise as
// (i+1, i, i+2); a fan's is (0, i+1, i+2). A strip's triangles that repeat a
// vertex (the joins between strips) are left out: they have no area by
// construction. A sequence too short for a triangle gives none.
std::vector<std::uint32_t> triangle_list(PrimitiveMode mode, const std::vector<std::uint32_t>& sequence);

}  // namespace xilight::scene
