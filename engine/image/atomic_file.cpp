#include "image/atomic_file.hpp"

#include "image/image_io.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <system_error>

namespace xilight::image {
namespace {

// The temporaries to remove when SIGINT, SIGTERM, SIGHUP or SIGPIPE (a reader
// of standard output gone) ends the process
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
        for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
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

// Copies `file` into the stream, whole; throws ImageError naming `target`.
void copy_into_stream(const std::filesystem::path& file, const OutputTarget& stream,
                      const std::filesystem::path& target) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw ImageError(target.string() + ": cannot read back " + file.string());
    // A FIFO or a device is opened as it is: no O_CREAT, no O_TRUNC.
    const int fd = stream.descriptor >= 0 ? stream.descriptor : ::open(stream.file.c_str(), O_WRONLY | O_NOCTTY);
    if (fd < 0) throw ImageError(describe(target) + ": cannot open: " + std::strerror(errno));
    if (stream.descriptor == 1) std::fflush(stdout);  // what was printed before comes first
    std::size_t written = 0;
    int error = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = errno;
            break;
        }
        written += std::size_t(n);
    }
    if (stream.descriptor < 0) ::close(fd);
    if (written < bytes.size()) throw ImageError(describe(target) + ": cannot write: " + std::strerror(error));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target, std::string extension) : target_(std::move(target)) {
    if (const auto error = unwritable_target(target_)) throw ImageError(*error);
    destination_ = resolve_output(target_);
    if (extension.empty()) extension = target_.extension().string();
    if (is_stream()) {
        // Beside /dev/stdout nothing may be created; the temporary folder is
        // where a stream's bytes wait until commit().
        std::string name = (std::filesystem::temp_directory_path() / "xilight-XXXXXX").string() + extension;
        const int fd = ::mkstemps(name.data(), int(extension.size()));
        if (fd < 0) throw ImageError(describe(target_) + ": cannot create a temporary file: " + std::strerror(errno));
        ::close(fd);
        temporary_ = name;
    } else {
        const std::filesystem::path& file = destination_.file;
        const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
        temporary_ = folder / ("." + file.stem().string() + ".tmp" + std::to_string(::getpid()) + extension);
    }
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
    if (is_stream()) {
        copy_into_stream(temporary_, destination_, target_);
        return;  // the destructor removes the temporary
    }
    std::error_code ec;
    std::filesystem::rename(temporary_, destination_.file, ec);
    if (ec) throw ImageError(target_.string() + ": cannot move the finished file into place: " + ec.message());
    committed_ = true;
}

}  // namespace xilight::image
