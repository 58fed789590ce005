#include "app/option_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace xilight::app {
namespace {

CLI::Validator checked_number(double low, double high, const std::string& description, bool whole) {
    const std::string expected = whole ? "expected a whole number " : "expected a number ";
    return CLI::Validator(
        [low, high, expected, description, whole](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            const bool parsed = end != text.c_str() && *end == '\0' && !std::isnan(value);
            if (!parsed || value < low || value > high || (whole && value != std::floor(value))) {
                return expected + description + ", got '" + text + "'";
            }
            return {};
        },
        description);
}

}  // namespace

CLI::Validator number_in(double low, double high, const std::string& description) {
    return checked_number(low, high, description, false);
}

CLI::Validator whole_number_in(double low, double high, const std::string& description) {
    return checked_number(low, high, description, true);
}

CLI::Validator option_check(const render::RenderOption& option) {
    return CLI::Validator(
        [&option](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            const bool parsed = end != text.c_str() && *end == '\0';
            const auto problem = option.problem(parsed ? value : std::nan(""));
            return problem ? *problem + ", got '" + text + "'" : std::string();
        },
        option.described());
}

}  // namespace xilight::app
