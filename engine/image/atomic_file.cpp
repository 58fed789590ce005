#include "image/atomic_file.hpp"

#include "image/image_io.hpp"

#include <unistd.h>

#include <system_error>

namespace xilight::image {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    std::filesystem::path folder = target_.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        throw ImageError(target_.string() + ": the folder " + folder.string() + " does not exist");
    }
    // Keep the extension: image writers pick the format from it.
    temporary_ = folder / ("." + target_.stem().string() + ".tmp" + std::to_string(::getpid()) +
                           target_.extension().string());
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::commit() {
    std::error_code ec;
    std::filesystem::rename(temporary_, target_, ec);
    if (ec) throw ImageError(target_.string() + ": cannot move the finished file into place: " + ec.message());
    committed_ = true;
}

}  // namespace xilight::image
