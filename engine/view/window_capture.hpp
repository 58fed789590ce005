// A copy of what the window shows: the swapchain image after the present
// and panel passes, copied by a "capture" pass of the frame graph into a
// host buffer. For the scripted `capture` event, which checks the present
// path (sRGB encoding included) against `xilight render`'s PNG.
#pragma once

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "xilight/graph/executable.hpp"

#include <glm/glm.hpp>

#include <filesystem>
#include <optional>

namespace xilight::view {

class WindowCapture {
public:
    WindowCapture(const gpu::Context& context, glm::uvec2 size, VkFormat format);

    // Adds the "capture" pass, which copies `target` into the buffer.
    void add(graph::Graph& graph, graph::ImageHandle target);
    // After the frame finished: the window's 8-bit sRGB values written as an image file.
    void write(const std::filesystem::path& file) const;

private:
    glm::uvec2 size_;
    bool bgra_;
    gpu::Buffer buffer_;
};

}  // namespace xilight::view
