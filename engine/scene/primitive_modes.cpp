#include "scene/primitive_modes.hpp"

namespace xilight::scene {

std::optional<PrimitiveMode> primitive_mode(int value) {
    if (value < int(PrimitiveMode::points) || value > int(PrimitiveMode::triangle_fan)) return std::nullopt;
    return PrimitiveMode(value);
}

std::string_view mode_name(PrimitiveMode mode) {
    switch (mode) {
    case PrimitiveMode::points: return "points";
    case PrimitiveMode::lines: return "lines";
    case PrimitiveMode::line_loop: return "a line loop";
    case PrimitiveMode::line_strip: return "a line strip";
    case PrimitiveMode::triangles: return "triangles";
    case PrimitiveMode::triangle_strip: return "a triangle strip";
    case PrimitiveMode::triangle_fan: return "a triangle fan";
    }
    return "an unknown mode";
}

std::vector<std::uint32_t> triangle_list(PrimitiveMode mode, const std::vector<std::uint32_t>& sequence) {
    if (mode == PrimitiveMode::triangles) return sequence;
    std::vector<std::uint32_t> list;
    if (!has_triangles(mode) || sequence.size() < 3) return list;
    list.reserve(3 * (sequence.size() - 2));
    for (std::size_t i = 0; i + 2 < sequence.size(); ++i) {
        std::uint32_t a = sequence[i], b = sequence[i + 1], c = sequence[i + 2];
        if (mode == PrimitiveMode::triangle_fan) {
            a = sequence[0];
            b = sequence[i + 1];
            c = sequence[i + 2];
        } else if (i % 2 == 1) {
            std::swap(a, b);
        }
        if (mode == PrimitiveMode::triangle_strip && (a == b || b == c || a == c)) continue;
        list.insert(list.end(), {a, b, c});
    }
    return list;
}

}  // namespace xilight::scene
