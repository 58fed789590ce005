#include "app/devices_command.hpp"

#include "app/exit_codes.hpp"
#include "app/failure.hpp"
#include "gpu/context.hpp"

#include <cstdio>
#include <exception>

namespace xilight::app {

CLI::App* add_devices_command(CLI::App& app, DevicesOptions& o) {
    CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan 1.3 devices and the one xilight would use");
    cmd->add_flag("--driver", o.driver_only, "Print only the chosen device's driver name and version");
    cmd->add_option("--device", o.device, "Device index or part of its name (overrides XILIGHT_DEVICE)");
    return cmd;
}

int run_devices(const DevicesOptions& o) {
    try {
        const gpu::Context context(gpu::ContextOptions{.device = o.device});
        if (o.driver_only) {
            std::printf("%s\n", context.driver_info().c_str());
            return exit_ok;
        }
        for (const std::string& line : gpu::Context::list_devices()) std::printf("%s\n", line.c_str());
        std::printf("xilight uses: %s (%s)\n", context.device_name().c_str(), context.driver_info().c_str());
        return exit_ok;
    } catch (const std::exception& e) {
        return fail(exit_no_device, e.what());  // it may quote --device or XILIGHT_DEVICE
    }
}

}  // namespace xilight::app
