#include "app/progress.hpp"

#include "app/console.hpp"
#include "app/failure.hpp"

#include <unistd.h>

#include <cstdio>

namespace xilight::app {
namespace {

bool forced = false;

// A terminal gets the line redrawn this often; a log a new line this often.
constexpr std::chrono::milliseconds terminal_period{250};
constexpr std::chrono::seconds log_period{5};

}  // namespace

void force_progress(bool force) { forced = force; }

Progress::Progress(std::string step) : step_(std::move(step)) {
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    if (forced || (terminal && verbosity() != Verbosity::quiet)) thread_ = std::thread([this] { run(); });
}

Progress::~Progress() {
    {
        const std::lock_guard lock(mutex_);
        done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void Progress::step(std::string what) {
    {
        const std::lock_guard lock(mutex_);
        step_ = std::move(what);
        step_changed_ = true;
    }
    wake_.notify_all();
}

void Progress::run() {
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    std::unique_lock lock(mutex_);
    if (wake_.wait_until(lock, start_ + progress_delay, [this] { return done_; })) return;
    auto last_line = std::chrono::steady_clock::now() - log_period;
    while (!done_) {
        const auto now = std::chrono::steady_clock::now();
        if (terminal || step_changed_ || now - last_line >= log_period) {
            show(terminal, std::chrono::duration<double>(now - start_).count());
            last_line = now;
            step_changed_ = false;
        }
        wake_.wait_for(lock, terminal ? terminal_period : std::chrono::milliseconds(log_period),
                       [this] { return done_ || step_changed_; });
    }
    if (terminal && shown_) std::fputs("\r\x1b[K", stderr);  // the results' lines start clean
}

void Progress::show(bool terminal, double seconds) {
    std::fprintf(stderr, "%sxilight: %s, %.0f s%s", terminal ? "\r\x1b[K" : "", one_line(step_).c_str(), seconds,
                 terminal ? "" : "\n");
    std::fflush(stderr);
    shown_ = true;
}

}  // namespace xilight::app
