#include "scene/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace xilight::scene {

glm::mat4 view_matrix(const Camera& camera) {
    return glm::lookAtRH(camera.position, camera.position + camera.forward, camera.up);
}

glm::mat4 projection_matrix(const Camera& camera, float aspect) {
    glm::mat4 projection =
        camera.orthographic()
            ? glm::orthoRH_ZO(-camera.ymag * aspect, camera.ymag * aspect, -camera.ymag, camera.ymag, camera.znear, camera.zfar)
            : glm::perspectiveRH_ZO(camera.yfov, aspect, camera.znear, camera.zfar);
    projection[1][1] = -projection[1][1];  // Vulkan's y points down the framebuffer
    return projection;
}

glm::vec2 project_to_pixel(const Camera& camera, glm::uvec2 image_size, glm::vec3 world) {
    const glm::vec2 size(image_size);
    const glm::vec4 clip = projection_matrix(camera, size.x / size.y) * view_matrix(camera) * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return (ndc * 0.5f + 0.5f) * size;
}

}  // namespace xilight::scene
