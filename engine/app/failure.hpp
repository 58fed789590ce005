// How a failed command is reported: one "xilight: ..." line on stderr and the
// exit code of its kind (exit_codes.hpp).
#pragma once

#include "text/one_line.hpp"

#include <string>

namespace xilight::app {

using text::one_line;

// Prints "xilight: MESSAGE" (as one line of UTF-8, text/one_line.hpp) on
// stderr and returns `code`.
int fail(int code, const std::string& message);

// For a `catch (...)` block around rendering: reports the exception being
// handled with the exit code of its kind. A bad option is exit_usage, an
// output that cannot be written exit_cannot_write, a failed Vulkan call or an
// exhausted heap exit_vulkan; any other exception gets `other_code`.
int fail_with_current_exception(int other_code);

}  // namespace xilight::app
