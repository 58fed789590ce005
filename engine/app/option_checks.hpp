// Checks of numeric command-line options whose messages read well: CLI11's
// PositiveNumber and NonNegativeNumber print DBL_MAX in full, its Range prints
// six decimals, and its range checks let NaN through.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace xilight::app {

// A number in [low, high]; `description` says which, e.g. ">= 0".
CLI::Validator number_in(double low, double high, const std::string& description);

// A whole number in [low, high], e.g. a count or a size in texels.
CLI::Validator whole_number_in(double low, double high, const std::string& description);

// One of `values`; `description` lists them, e.g. "1, 2, 4 or 8".
CLI::Validator whole_number_of(std::vector<double> values, const std::string& description);

}  // namespace xilight::app
