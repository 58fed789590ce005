#include "app/console.hpp"

#include "app/failure.hpp"

#include <cstdio>
#include <mutex>

namespace xilight::app {
namespace {

Verbosity current = Verbosity::normal;

// The progress thread draws while the main thread writes.
std::mutex stderr_mutex;
bool status_drawn = false;

void erase_status_line() {  // with stderr_mutex held
    if (status_drawn) std::fputs("\r\x1b[K", stderr);
    status_drawn = false;
}

void print(const std::string& prefix, const std::string& line) { write_line(prefix + line); }

}  // namespace

void write_line(const std::string& line) {
    const std::lock_guard lock(stderr_mutex);
    erase_status_line();
    std::fprintf(stderr, "xilight: %s\n", one_line(line).c_str());
}

void draw_status_line(const std::string& text) {
    const std::lock_guard lock(stderr_mutex);
    std::fprintf(stderr, "\r\x1b[Kxilight: %s", one_line(text).c_str());
    std::fflush(stderr);
    status_drawn = true;
}

void clear_status_line() {
    const std::lock_guard lock(stderr_mutex);
    erase_status_line();
    std::fflush(stderr);
}

void set_verbosity(Verbosity verbosity) { current = verbosity; }
Verbosity verbosity() { return current; }

void inform(const std::string& line) {
    if (current != Verbosity::quiet) print("", line);
}
void warning(const std::string& line) {
    if (current != Verbosity::quiet) print("warning: ", line);
}
void note(const std::string& line) {
    if (current != Verbosity::quiet) print("note: ", line);
}
void detail(const std::string& line) {
    if (current == Verbosity::verbose) print("", line);
}

}  // namespace xilight::app
