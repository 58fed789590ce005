// A temporary file beside a target, renamed over it on commit() and removed
// otherwise: the target is either the old file or the complete new one. The
// temporary is also removed when SIGINT, SIGTERM or SIGHUP ends the process
// (unless the program handles those signals itself).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace xilight::image {

// Why `target` cannot be written atomically (its folder is missing, or it
// exists and is not a regular file), or nullopt. AtomicFile throws it; a
// command checks it before doing any work.
std::optional<std::string> unwritable_target(const std::filesystem::path& target);

class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();  // removes the temporary if commit() was not reached
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Where to write: same folder and extension as the target.
    const std::filesystem::path& temporary() const { return temporary_; }
    void commit();  // throws ImageError when the rename fails

private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    bool committed_ = false;
    int signal_slot_ = -1;  // its entry in the table the signal handler removes
};

}  // namespace xilight::image
