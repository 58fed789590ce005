#include "app/failure.hpp"

#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "image/image_io.hpp"
#include "render/options.hpp"
#include "xilight/graph/executable.hpp"

#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>

namespace xilight::app {
namespace {

// What a user can make of the results a device really returns mid-run.
std::string vulkan_hint(VkResult result) {
    switch (result) {
    case VK_ERROR_DEVICE_LOST: return " (the device was lost: a driver crash, a GPU reset or a hang)";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return " (the device is out of memory: try a smaller --size or --shadow-map)";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return " (the driver is out of host memory)";
    default: return "";
    }
}

}  // namespace

int fail(int code, const std::string& message) {
    write_line(message);
    return code;
}

int fail_with_current_exception(int other_code) {
    try {
        throw;
    } catch (const render::SettingError& e) {
        return fail(exit_usage, std::string("--") + e.what());  // the renderer's setting is this option
    } catch (const std::invalid_argument& e) {
        return fail(exit_usage, e.what());
    } catch (const image::ImageError& e) {
        return fail(exit_cannot_write, e.what());
    } catch (const graph::VulkanError& e) {
        return fail(exit_vulkan, std::string("Vulkan error: ") + e.what() + vulkan_hint(e.result()));
    } catch (const std::bad_alloc&) {
        return fail(exit_vulkan, "out of host memory");
    } catch (const std::exception& e) {
        return fail(other_code, e.what());
    }
}

}  // namespace xilight::app
