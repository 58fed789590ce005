#include "image/captured_stderr.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace xilight::image {

CapturedStderr::CapturedStderr() {
    std::fflush(stderr);
    std::error_code ec;
    std::string name = (std::filesystem::temp_directory_path(ec) / "xilight-stderr-XXXXXX").string();
    captured_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (captured_ < 0) return;
    ::unlink(name.c_str());  // gone when closed, even after a crash
    saved_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
    if (saved_ < 0 || ::dup2(captured_, STDERR_FILENO) < 0) {
        if (saved_ >= 0) ::close(saved_);
        ::close(captured_);
        saved_ = captured_ = -1;
    }
}

CapturedStderr::~CapturedStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    ::close(captured_);
}

std::vector<std::string> CapturedStderr::lines() const {
    std::vector<std::string> lines;
    if (captured_ < 0) return lines;
    std::fflush(stderr);
    std::string text(16384, '\0');
    const ssize_t n = ::pread(captured_, text.data(), text.size(), 0);
    text.resize(n > 0 ? std::size_t(n) : 0);
    for (std::size_t begin = 0; begin < text.size();) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        std::string line = text.substr(begin, end - begin);
        begin = end + 1;
        if (!line.empty() && std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
    }
    return lines;
}

}  // namespace xilight::image
