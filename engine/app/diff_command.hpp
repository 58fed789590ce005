// `xilight diff`: compares a golden image with an actual one for CI
// (docs/diff.md), with the flags, spellings (idiff_spellings.hpp) and exit
// codes of OpenImageIO's idiff.
#pragma once

#include "diff/diff.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>

namespace xilight::app {

// diff's own exit codes, those of idiff; a bad command line is exit_usage
// (64) as for every subcommand.
enum DiffExitCode : int {
    diff_pass = 0,        // within the tolerances
    diff_warning = 1,     // failing pixels excused by --failpercent, or warning pixels beyond --warnpercent
    diff_fail = 2,        // outside the tolerances
    diff_mismatch = 3,    // the sizes or colour channel counts differ; nothing was compared
    diff_file_error = 4,  // an input cannot be read, or an output file cannot be written
};

struct DiffOptions {
    std::filesystem::path golden;
    std::filesystem::path actual;
    std::filesystem::path difference;  // -o; empty: none
    std::filesystem::path heatmap;     // empty: none
    std::filesystem::path json;        // empty: none
    std::filesystem::path html;        // --html DIR; empty: none
    std::string format;                // of -o; empty: its extension
    diff::DiffTolerances tolerances;
    std::optional<double> warn;  // unset: the --fail value
    bool absolute = false;
    float scale = 1.0f;
    bool only_if_different = false;  // -od: -o only when some value differs
    bool all_parts = false;          // -a: every subimage and MIP level
};

// Adds the subcommand and its options to `app`; `options` receives the values.
CLI::App* add_diff_command(CLI::App& app, DiffOptions& options);

// Runs it: prints a one-line summary on stdout, writes the requested files
// (for a failure too) and returns the exit code. Errors are one line on stderr.
int run_diff(const DiffOptions& options);

}  // namespace xilight::app
