// libFuzzer target: any bytes given to the glTF loader either load or throw
// SceneError (or PoseError, for a pose the file cannot give). Anything else
// (a crash, a sanitizer report, another exception, a hang) is a bug. Each
// input is loaded at rest and posed by its first animation at 1.5 s, so that
// the animation samplers run on it too. Run by scripts/fuzz.sh.
#include "scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // External URIs in the input resolve beside this name, in a folder with no files.
    static const std::filesystem::path file = std::filesystem::temp_directory_path() / "xilight-fuzz" / "input.gltf";
    const std::span<const unsigned char> bytes(data, size);
    for (const xilight::scene::LoadOptions& options :
         {xilight::scene::LoadOptions{}, xilight::scene::LoadOptions{.pose = {.seconds = 1.5}}}) {
        try {
            xilight::scene::load_gltf_from_memory(bytes, file, options);
        } catch (const xilight::scene::SceneError&) {
            return 0;  // the posed load would fail the same way
        } catch (const xilight::scene::PoseError&) {
        }
    }
    return 0;
}
