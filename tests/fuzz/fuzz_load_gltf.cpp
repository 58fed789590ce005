// libFuzzer target: any bytes given to the glTF loader either load or throw
// SceneError. Anything else (a crash, a sanitizer report, another exception,
// a hang) is a bug. Run by scripts/fuzz.sh.
#include "scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // External URIs in the input resolve beside this name, in a folder with no files.
    static const std::filesystem::path file = std::filesystem::temp_directory_path() / "xilight-fuzz" / "input.gltf";
    try {
        xilight::scene::load_gltf_from_memory(std::span<const unsigned char>(data, size), file);
    } catch (const xilight::scene::SceneError&) {
    }
    return 0;
}
