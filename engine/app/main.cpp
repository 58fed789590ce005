// xilight: the standalone renderer. Subcommands live in their own files.
#include "app/devices_command.hpp"
#include "app/diff_command.hpp"
#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "app/failure.hpp"
#include "app/idiff_spellings.hpp"
#include "app/info_command.hpp"
#include "app/option_checks.hpp"
#include "app/progress.hpp"
#include "app/render_command.hpp"
#include "app/view_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// The command line as CLI11 takes it (last word first), with idiff's
// spellings after "diff".
std::vector<std::string> arguments(CLI::App& app, int argc, char** argv) {
    std::vector<std::string> words(argv + 1, argv + argc);
    // The command is the first word that names one (an option's value, such
    // as --progress-after's, never does).
    const auto command = std::find_if(words.begin(), words.end(), [&](const std::string& w) {
        return !app.get_subcommands([&](CLI::App* c) { return c->check_name(w); }).empty();
    });
    if (command != words.end() && *command == "diff") {
        const auto rewritten = xilight::app::with_idiff_spellings({command + 1, words.end()});
        words.erase(command + 1, words.end());
        words.insert(words.end(), rewritten.begin(), rewritten.end());
    }
    std::reverse(words.begin(), words.end());
    return words;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"xilight: Vulkan renderer of the thesis 'Better ambient light for virtual environments using the GPU'"};
    app.set_version_flag("--version", "xilight " XILIGHT_VERSION);
    bool quiet = false, verbose = false, progress = false;
    app.add_flag("-q,--quiet", quiet, "Print errors only: no device line, warnings, notes or passing verdicts");
    app.add_flag("-v,--verbose", verbose, "Print details too: the settings as completed, timings, all metrics");
    app.add_flag("--progress", progress,
                 "Show what a long run is doing on stderr even when it is not a terminal (a terminal gets it anyway)");
    double progress_after = std::chrono::duration<double>(xilight::app::default_progress_delay).count();
    app.add_option("--progress-after", progress_after,
                   "Seconds a run goes before it shows the progress line (default 2; 0: at once)")
        ->check(xilight::app::number_in(0.0, 86400.0, "from 0 to 86400"));
    app.fallthrough();  // the options above may come after the command too: xilight diff a.png b.png -q
    app.require_subcommand(1);
    xilight::app::RenderOptions render_options;
    CLI::App* render = xilight::app::add_render_command(app, render_options);
    xilight::app::DevicesOptions devices_options;
    CLI::App* devices = xilight::app::add_devices_command(app, devices_options);
    xilight::app::DiffOptions diff_options;
    CLI::App* diff = xilight::app::add_diff_command(app, diff_options);
    xilight::app::ViewOptions view_options;
    CLI::App* view = xilight::app::add_view_command(app, view_options);
    xilight::app::InfoOptions info_options;
    CLI::App* info = xilight::app::add_info_command(app, info_options);
    try {
        std::vector<std::string> words = arguments(app, argc, argv);
        app.parse(words);
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line, like every other error (CLI11's own report takes two).
        std::string message = e.what();
        if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* c) { return c->check_name(argv[1]); }).empty()) {
            message = std::string("unknown command '") + argv[1] + "' (expected render, view, diff, info or devices)";
        }
        return xilight::app::fail(xilight::app::exit_usage, message + " (see xilight --help)");
    }
    if (quiet && verbose) return xilight::app::fail(xilight::app::exit_usage, "-q and -v contradict each other");
    xilight::app::set_verbosity(quiet     ? xilight::app::Verbosity::quiet
                                : verbose ? xilight::app::Verbosity::verbose
                                          : xilight::app::Verbosity::normal);
    xilight::app::configure_progress(progress, std::chrono::round<std::chrono::milliseconds>(
                                                   std::chrono::duration<double>(progress_after)));
    int code = xilight::app::exit_usage;
    try {
        if (render->parsed()) code = xilight::app::run_render(render_options);
        if (devices->parsed()) code = xilight::app::run_devices(devices_options);
        if (diff->parsed()) code = xilight::app::run_diff(diff_options);
        if (view->parsed()) code = xilight::app::run_view(view_options);
        if (info->parsed()) code = xilight::app::run_info(info_options);
    } catch (...) {
        // What the commands do not expect (std::bad_alloc, say) still ends in one line and a documented code.
        return xilight::app::fail_with_current_exception(xilight::app::exit_vulkan);
    }
    // A listing or a verdict summary that did not reach its reader (a full disk) is a failure too.
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        return xilight::app::fail(xilight::app::exit_cannot_write, "cannot write to standard output");
    }
    return code;
}
