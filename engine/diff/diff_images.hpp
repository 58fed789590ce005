// The pictures of a comparison, for the image library's own files (diff.cpp
// and diff_report.cpp): this header needs OpenImageIO's, which the library
// keeps private.
#pragma once

#include "diff/diff.hpp"

#include <OpenImageIO/imagebuf.h>

#include <string>

namespace xilight::diff {

// The heat map of write_heatmap(), as 8-bit-ready RGB floats. Throws ImageError.
OIIO::ImageBuf heatmap_image(const DiffResult& result);

}  // namespace xilight::diff
