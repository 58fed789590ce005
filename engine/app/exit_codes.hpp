// The exit codes of the xilight binary (documented in README.md), after
// BSD sysexits where one fits.
#pragma once

namespace xilight::app {

enum ExitCode : int {
    exit_ok = 0,
    exit_validation = 3,        // --validate: the Vulkan validation layers reported messages
    exit_usage = 64,            // bad command line
    exit_bad_scene = 65,        // the scene file is malformed or unusable
    exit_no_input = 66,         // the scene file is missing or unreadable
    exit_no_device = 69,        // no usable Vulkan 1.3 device (or validation layers missing)
    exit_vulkan = 70,           // a Vulkan call failed while rendering (device lost, out of memory), or host memory ran out
    exit_cannot_write = 73,     // an output file cannot be written
};

}  // namespace xilight::app
