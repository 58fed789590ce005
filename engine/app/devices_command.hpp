// `xilight devices`: the Vulkan 1.3 devices, and which one xilight picks.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace xilight::app {

struct DevicesOptions {
    bool driver_only = false;  // print only the chosen device's driver (for golden tests)
    std::string device;
};

CLI::App* add_devices_command(CLI::App& app, DevicesOptions& options);
int run_devices(const DevicesOptions& options);

}  // namespace xilight::app
