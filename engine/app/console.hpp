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

// Writes "xilight: LINE" and a newline on stderr, whatever the verbosity.
// Every line written through here (errors too, failure.hpp) first clears a
// progress line drawn on a terminal, so that no line runs into it.
void write_line(const std::string& line);
// The progress line on a terminal: TEXT drawn in place of the last one, with
// no newline; the next write_line or clear_status_line clears it.
void draw_status_line(const std::string& text);
void clear_status_line();

}  // namespace xilight::app
