// `xilight diff --html DIR`: one self-contained page, DIR/report.html, with
// the verdict, the metrics and tolerances, the worst pixel, and the golden,
// actual and heat-map images inlined, the heat map with its colour scale.
#pragma once

#include "diff/diff.hpp"

#include <filesystem>

namespace xilight::diff {

// The page's comparison lies between these two lines, each on a line of its
// own, so that a page of many comparisons (the golden-test wrapper's
// report.html) can gather them.
inline constexpr const char* report_section_begin = "<!-- xilight diff section -->";
inline constexpr const char* report_section_end = "<!-- /xilight diff section -->";

// Creates `folder` if needed and writes report.html into it, atomically.
// Throws ImageError.
void write_diff_report(const std::filesystem::path& folder, const DiffResult& result);

}  // namespace xilight::diff
