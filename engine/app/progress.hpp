// A progress line on standard error for runs that take a while: what the run
// is doing and for how long. It appears once the run has taken
// `progress_delay`, when standard error is a terminal (updated in place) or
// when --progress asked for it (a line per step and every few seconds, for
// logs). It is off in CI logs and with --quiet unless --progress is given.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace xilight::app {

inline constexpr std::chrono::milliseconds progress_delay{2000};

// --progress: show it even when standard error is not a terminal.
void force_progress(bool forced);

class Progress {
public:
    explicit Progress(std::string step);  // starts the clock
    ~Progress();                          // clears the line
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void step(std::string what);  // e.g. "rendering 3000x3000"

private:
    void run();
    void show(bool terminal, double seconds);

    const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string step_;
    bool step_changed_ = true;
    bool done_ = false;
    bool shown_ = false;
    std::thread thread_;
};

}  // namespace xilight::app
