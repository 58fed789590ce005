#include "app/progress.hpp"

#include "app/console.hpp"

#include <unistd.h>

#include <cstdio>

namespace xilight::app {
namespace {

bool forced = false;
std::chrono::milliseconds delay = default_progress_delay;

// A terminal gets the line redrawn this often; a log a new line this often.
constexpr std::chrono::milliseconds terminal_period{250};
constexpr std::chrono::seconds log_period{5};

}  // namespace

void configure_progress(bool force, std::chrono::milliseconds after) {
    forced = force;
    delay = after;
}

Progress::Progress(std::string step)
    : delay_(delay), terminal_(::isatty(STDERR_FILENO) == 1), step_(std::move(step)) {
    active_ = forced || (terminal_ && verbosity() != Verbosity::quiet);
    if (!active_) return;
    if (delay_ <= std::chrono::milliseconds::zero()) show(start_);  // the first step too starts shown
    thread_ = std::thread([this] { run(); });
}

Progress::~Progress() {
    {
        const std::lock_guard lock(mutex_);
        done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (terminal_) clear_status_line();  // the results' lines start clean
}

void Progress::step(std::string what) {
    const std::lock_guard lock(mutex_);
    step_ = std::move(what);
    const auto now = Clock::now();
    if (active_ && now >= start_ + delay_) show(now);
}

// Shows the first line when the delay has passed, then keeps it fresh: a
// terminal's redrawn every terminal_period, a log's repeated every log_period.
void Progress::run() {
    std::unique_lock lock(mutex_);
    if (wake_.wait_until(lock, start_ + delay_, [this] { return done_; })) return;
    while (!done_) {
        const auto now = Clock::now();
        if (terminal_ || !shown_ || now - last_shown_ >= log_period) show(now);
        wake_.wait_until(lock, terminal_ ? now + terminal_period : last_shown_ + log_period, [this] { return done_; });
    }
}

void Progress::show(Clock::time_point now) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, ", %.0f s", std::chrono::duration<double>(now - start_).count());
    if (terminal_) {
        draw_status_line(step_ + seconds);
    } else {
        write_line(step_ + seconds);
    }
    shown_ = true;
    last_shown_ = now;
}

}  // namespace xilight::app
