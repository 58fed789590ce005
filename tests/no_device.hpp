// What a test does when it finds no Vulkan device: it skips, so that the
// suite still runs where there is none, unless XILIGHT_REQUIRE_DEVICE is set
// (scripts/test.sh sets it: it installed lavapipe, so a missing device is a
// broken install there, and a skip would read as a pass).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string_view>

namespace xilight::tests {

inline bool device_required() {
    const char* value = std::getenv("XILIGHT_REQUIRE_DEVICE");
    return value != nullptr && std::string_view(value) != "" && std::string_view(value) != "0";
}

}  // namespace xilight::tests

// Ends the test (or its SetUp) for want of a device: a failure when one is
// required, a skip otherwise. `reason` is streamed after the message.
#define XILIGHT_NO_DEVICE(reason)                                                                      \
    do {                                                                                               \
        if (::xilight::tests::device_required()) {                                                     \
            FAIL() << "no Vulkan device, and XILIGHT_REQUIRE_DEVICE is set: " << reason;             \
        }                                                                                              \
        GTEST_SKIP() << "no Vulkan device: " << reason;                                                \
    } while (false)
