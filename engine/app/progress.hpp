// A progress line on standard error for runs that take a while: what the run
// is doing and for how long. It appears once the run has taken the delay
// (2 s, or --progress-after), when standard error is a terminal (updated in
// place) or when --progress asked for it (a line per step and every few
// seconds, for logs). It is off in CI logs and with --quiet unless
// --progress is given.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace xilight::app {

inline constexpr std::chrono::milliseconds default_progress_delay{2000};

// --progress: show it even when standard error is not a terminal;
// --progress-after: how long a run goes before it shows the line.
void configure_progress(bool forced, std::chrono::milliseconds delay);

class Progress {
public:
    explicit Progress(std::string step);  // starts the clock
    ~Progress();                          // clears the line
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // A new step, e.g. "rendering 3000x3000": shown as it starts once the
    // delay has passed, so what a log shows depends on the steps, not on
    // when the thread that refreshes the line runs.
    void step(std::string what);

private:
    using Clock = std::chrono::steady_clock;
    void run();
    void show(Clock::time_point now);  // with mutex_ held

    const Clock::time_point start_ = Clock::now();
    const std::chrono::milliseconds delay_;
    const bool terminal_;
    bool active_ = false;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string step_;
    bool done_ = false;
    bool shown_ = false;
    Clock::time_point last_shown_;
    std::thread thread_;
};

}  // namespace xilight::app
