// What a run tells on standard error besides its errors, as -q/--quiet and
// -v/--verbose ask: errors always; the device, warnings, notes and "wrote"
// lines unless quiet; details (settings as completed, timings) when verbose.
#pragma once

#include <string>

namespace xilight::app {

enum class Verbosity { quiet, normal, verbose };

void set_verbosity(Verbosity verbosity);
Verbosity verbosity();

void inform(const std::string& line);   // "xilight: LINE", unless quiet
void warning(const std::string& line);  // "xilight: warning: LINE", unless quiet
void note(const std::string& line);     // "xilight: note: LINE", unless quiet
void detail(const std::string& line);   // "xilight: LINE", only when verbose

}  // namespace xilight::app
