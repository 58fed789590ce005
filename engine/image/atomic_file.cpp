#include "image/atomic_file.hpp"

#include "image/image_io.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <system_error>

namespace xilight::image {
namespace {

// The temporaries to remove when SIGINT, SIGTERM or SIGHUP ends the process
// mid-write. A fixed table: a signal handler may only do what is
// async-signal-safe (read memory, unlink, raise).
struct PendingTemporary {
    std::atomic<bool> used{false};
    char path[4096];
};
PendingTemporary pending[16];

extern "C" void remove_temporaries_and_die(int signal) {
    for (const PendingTemporary& slot : pending) {
        if (slot.used.load()) ::unlink(slot.path);
    }
    ::signal(signal, SIG_DFL);
    ::raise(signal);
}

// Once per process, for the signals the program leaves at their default.
void install_signal_handlers() {
    static const bool installed = [] {
        for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction current {};
            if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
            struct sigaction action {};
            action.sa_handler = &remove_temporaries_and_die;
            sigemptyset(&action.sa_mask);
            ::sigaction(signal, &action, nullptr);
        }
        return true;
    }();
    (void)installed;
}

// The slot now holding `path`, or -1 (table full, path too long: the file is
// then only removed by a normal exit).
int remember(const std::filesystem::path& path) {
    install_signal_handlers();
    const std::string text = path.string();
    if (text.size() >= sizeof(PendingTemporary::path)) return -1;
    static std::mutex claiming;  // one writer of the table at a time; the handler only reads it
    const std::lock_guard lock(claiming);
    int slot = -1;
    for (int i = 0; i < int(std::size(pending)) && slot < 0; ++i) {
        if (pending[i].used.load()) continue;
        std::memcpy(pending[i].path, text.c_str(), text.size() + 1);
        pending[i].used.store(true);
        slot = i;
    }
    return slot;
}

void forget(int slot) {
    if (slot >= 0) pending[slot].used.store(false);
}

}  // namespace

std::optional<std::string> unwritable_target(const std::filesystem::path& target) {
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        return target.string() + ": the folder " + folder.string() + " does not exist";
    }
    // Renaming over a folder fails late, and over a FIFO or a device (say
    // /dev/stdout) would replace the node itself.
    const auto status = std::filesystem::status(target, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        return target.string() + ": exists and is not a regular file";
    }
    return std::nullopt;
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    if (const auto error = unwritable_target(target_)) throw ImageError(*error);
    const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
    // Keep the extension: image writers pick the format from it.
    temporary_ = folder / ("." + target_.stem().string() + ".tmp" + std::to_string(::getpid()) +
                           target_.extension().string());
    signal_slot_ = remember(temporary_);
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
    }
    forget(signal_slot_);
}

void AtomicFile::commit() {
    std::error_code ec;
    std::filesystem::rename(temporary_, target_, ec);
    if (ec) throw ImageError(target_.string() + ": cannot move the finished file into place: " + ec.message());
    committed_ = true;
}

}  // namespace xilight::image
