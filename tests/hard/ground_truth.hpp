// Where the shadows of a scene really are, by casting rays on the CPU in
// double precision: what the camera sees at each pixel centre, and whether
// that point sees the light's position (the point the shadow map is rendered
// from). The scenes are a few dozen triangles, so every ray tests them all.
#pragma once

#include "hard_case.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace xilight::hard {

class RayCaster {
public:
    explicit RayCaster(const scene::Scene& scene);

    struct Hit {
        double distance = 0.0;
        std::size_t primitive = 0;
        glm::dvec3 normal{0.0};  // the triangle's, unit length
        std::size_t first_index = 0;  // of the triangle's corners in the primitive's indices
        glm::dvec2 barycentric{0.0};  // weights of its second and third corners at the hit
    };
    // The nearest surface the camera sees along the ray: single-sided
    // triangles are invisible from behind, as the forward pass culls them.
    std::optional<Hit> camera_hit(glm::dvec3 origin, glm::dvec3 direction) const;

    // Whether a triangle of any primitive but `skip` lies strictly between
    // the two points. Occluders are opaque from both sides.
    bool occluded(glm::dvec3 from, glm::dvec3 to, std::size_t skip) const;

private:
    struct Triangle {
        glm::dvec3 a, edge1, edge2;
        std::size_t primitive;
        std::size_t first_index;
        bool double_sided;
    };
    std::vector<Triangle> triangles_;
};

// The unit direction of the camera ray through image point (x, y) (pixels,
// from the top-left corner) of an image of `size`, from the camera's position.
glm::dvec3 camera_ray(const scene::Scene& scene, glm::uvec2 size, double x, double y);

// Per pixel of an image of `size`, seen through the scene's camera. A pixel
// is a receiver when `phong_without_ambient` shows direct light there.
std::vector<PixelTruth> compute_ground_truth(const scene::Scene& scene, glm::uvec2 size,
                                             const render::LightView& light_view,
                                             const render::FrameResult& phong_without_ambient);

}  // namespace xilight::hard
