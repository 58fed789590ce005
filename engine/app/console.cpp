#include "app/console.hpp"

#include "app/failure.hpp"

#include <cstdio>

namespace xilight::app {
namespace {

Verbosity current = Verbosity::normal;

void print(const std::string& prefix, const std::string& line) {
    std::fprintf(stderr, "xilight: %s%s\n", prefix.c_str(), one_line(line).c_str());
}

}  // namespace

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
