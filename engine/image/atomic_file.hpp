// A temporary file for one output (output_target.hpp), removed unless
// commit() is reached. For a file, it lies beside the file (the target of a
// link) and is renamed over it: the file is either the old one or the
// complete new one. For a stream, it lies in the temporary folder, and
// commit() copies it into the stream. The temporary is also removed when
// SIGINT, SIGTERM, SIGHUP or SIGPIPE ends the process (unless the program
// handles those signals itself).
#pragma once

#include "image/output_target.hpp"

#include <filesystem>
#include <string>

namespace xilight::image {

class AtomicFile {
public:
    // `extension` of the temporary, which image writers may read its format
    // from; default: the target's.
    explicit AtomicFile(std::filesystem::path target, std::string extension = {});
    ~AtomicFile();  // removes the temporary if commit() was not reached
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Where to write: same folder and extension as the target.
    const std::filesystem::path& temporary() const { return temporary_; }
    bool is_stream() const { return destination_.kind == OutputTarget::Kind::stream; }
    void commit();  // throws ImageError when the rename or the copy fails

private:
    std::filesystem::path target_;  // as named, for messages
    OutputTarget destination_;
    std::filesystem::path temporary_;
    bool committed_ = false;
    int signal_slot_ = -1;  // its entry in the table the signal handler removes
};

}  // namespace xilight::image
