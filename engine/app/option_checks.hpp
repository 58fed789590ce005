// Checks of numeric command-line options whose messages read well: CLI11's
// PositiveNumber and NonNegativeNumber print DBL_MAX in full, its Range prints
// six decimals, and its range checks let NaN through.
#pragma once

#include "render/options.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace xilight::app {

// A number in [low, high]; `description` says which, e.g. ">= 0".
CLI::Validator number_in(double low, double high, const std::string& description);

// A whole number in [low, high], e.g. a count or a size in texels.
CLI::Validator whole_number_in(double low, double high, const std::string& description);

// A value that `option`'s row accepts (render/options.hpp), with its row's words.
CLI::Validator option_check(const render::RenderOption& option);

}  // namespace xilight::app
