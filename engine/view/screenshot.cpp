#include "view/screenshot.hpp"

#include "image/image_io.hpp"
#include "render/renderer.hpp"
#include "view/render_command_line.hpp"

namespace xilight::view {

Screenshot save_screenshot(const gpu::Context& context, const scene::Scene& scene,
                           const std::filesystem::path& scene_file, const render::RenderSettings& settings,
                           const image::Display& display, const render::ShaderCode& shaders,
                           const std::filesystem::path& file) {
    image::format_for(file);  // a bad extension fails before any work
    render::RenderSettings still = settings;
    still.probes.progressive = false;  // a still frame, converged as xilight render converges it
    render::Renderer renderer(context, scene, still, {}, shaders);
    const render::FrameResult frame = renderer.render();
    Screenshot shot{file, std::filesystem::path(file).replace_extension(".sh")};
    image::OutputFiles outputs;
    outputs.add_image(shot.image, frame.size, frame.rgba, std::nullopt, display);
    outputs.add_text(shot.command_file,
                     render_command_line(running_binary(), scene_file, file, settings, display, scene.origin, scene.pose) + "\n");
    outputs.commit();
    return shot;
}

}  // namespace xilight::view
