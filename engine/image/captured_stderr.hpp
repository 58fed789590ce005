// What the image libraries print themselves. libpng's default handlers write
// "libpng error: IDAT: Read error: hit end of file" to stderr, once for every
// time OpenImageIO opens a truncated file, beside the error OpenImageIO
// returns anyway; libtiff and libjpeg print their warnings the same way.
// xilight's stderr holds its own lines only, so reading goes through this.
#pragma once

#include <string>
#include <vector>

namespace xilight::image {

// While one lives, file descriptor 2 is a temporary file: whatever the
// process writes to stderr lands there. Only for a single-threaded stretch
// that prints nothing itself (a line of xilight's would be caught too). When
// no temporary file can be made, stderr is left as it is.
class CapturedStderr {
public:
    CapturedStderr();
    ~CapturedStderr();  // stderr is the terminal or log again
    CapturedStderr(const CapturedStderr&) = delete;
    CapturedStderr& operator=(const CapturedStderr&) = delete;

    // The distinct non-empty lines written so far, in order, as written (the
    // first 16 KiB).
    std::vector<std::string> lines() const;

private:
    int saved_ = -1;    // the real stderr
    int captured_ = -1; // the temporary file
};

}  // namespace xilight::image
