#include "image/output_target.hpp"

#include "image/image_io.hpp"

#include <sys/stat.h>

#include <system_error>

namespace xilight::image {
namespace {

// Links are followed by hand, not by canonical(): a link's target may not
// exist yet (it is then created), and only the last component is a link
// whose target gets replaced.
std::filesystem::path follow_links(const std::filesystem::path& named) {
    std::filesystem::path path = named;
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec))) return path;
        const std::filesystem::path target = std::filesystem::read_symlink(path, ec);
        if (ec) throw ImageError(named.string() + ": cannot read the link: " + ec.message());
        path = target.is_absolute() ? target : path.parent_path() / target;
    }
    throw ImageError(named.string() + ": too many levels of symbolic links");
}

bool same_node(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

}  // namespace

OutputTarget resolve_output(const std::filesystem::path& named) {
    if (named == "-") return {OutputTarget::Kind::stream, named, 1};
    struct stat node {};
    if (::stat(named.c_str(), &node) == 0) {
        // /dev/stdout, /proc/self/fd/1 or a link to them: the log or pipe it
        // stands for must get the output, not be replaced by a file.
        for (const int descriptor : {1, 2}) {
            struct stat standard {};
            if (::fstat(descriptor, &standard) == 0 && same_node(node, standard)) {
                return {OutputTarget::Kind::stream, named, descriptor};
            }
        }
        if (S_ISCHR(node.st_mode) || S_ISFIFO(node.st_mode)) return {OutputTarget::Kind::stream, named, -1};
    }
    return {OutputTarget::Kind::file, follow_links(named), -1};
}

std::optional<std::string> unwritable_target(const std::filesystem::path& named) {
    OutputTarget target;
    try {
        target = resolve_output(named);
    } catch (const ImageError& e) {
        return e.what();
    }
    if (target.kind == OutputTarget::Kind::stream) return std::nullopt;
    const std::filesystem::path& file = target.file;
    const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
    const std::string through = file == named ? "" : " (the link's target " + file.string() + ")";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        return named.string() + through + ": the folder " + folder.string() + " does not exist";
    }
    const auto status = std::filesystem::status(file, ec);
    if (std::filesystem::is_directory(status)) return named.string() + through + ": is a folder";
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        return named.string() + through + ": exists and is neither a regular file, a character device nor a FIFO";
    }
    return std::nullopt;
}

bool same_destination(const std::filesystem::path& a, const std::filesystem::path& b) {
    try {
        const OutputTarget ta = resolve_output(a), tb = resolve_output(b);
        if (ta.kind == OutputTarget::Kind::stream && ta.descriptor >= 0) return ta.descriptor == tb.descriptor;
        std::error_code ec;
        if (std::filesystem::equivalent(ta.file, tb.file, ec)) return true;
        const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(ta.file, ec), ec);
        const auto cb = std::filesystem::weakly_canonical(std::filesystem::absolute(tb.file, ec), ec);
        return !ca.empty() && ca == cb;
    } catch (const ImageError&) {
        return false;  // a loop of links: unwritable_target reports it
    }
}

std::string describe(const std::filesystem::path& named) { return named == "-" ? "standard output" : named.string(); }

}  // namespace xilight::image
