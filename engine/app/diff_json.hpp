// The JSON of `xilight diff --json` (docs/diff.md): verdict, images,
// tolerances as applied, metrics and the worst pixel.
#pragma once

#include "diff/diff.hpp"

#include <string>

namespace xilight::app {

// Infinite values (PSNR of identical images, unset limits) are written as null.
std::string result_json(const diff::DiffResult& result);

}  // namespace xilight::app
