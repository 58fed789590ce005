# Vulkan errors the renderer must report as such (issue 6): a test-only layer
# makes chosen calls fail as a real device does (device lost, out of device
# memory, missing features), and test_vulkan_faults.sh runs `xilight render`
# and `xilight view` through it.
add_library(xilight_fault_layer MODULE fault_layer.cpp)
target_link_libraries(xilight_fault_layer PRIVATE Vulkan::Headers)
set_target_properties(xilight_fault_layer PROPERTIES CXX_VISIBILITY_PRESET hidden)

# The loader finds the layer by this manifest, in the folder VK_ADD_LAYER_PATH adds.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers/xilight_fault_layer.json CONTENT [[
{
  "file_format_version": "1.1.2",
  "layer": {
    "name": "VK_LAYER_XILIGHT_fault_injection",
    "type": "GLOBAL",
    "library_path": "$<TARGET_FILE:xilight_fault_layer>",
    "api_version": "1.3.0",
    "implementation_version": "1",
    "description": "xilight tests: Vulkan calls that fail on request (XILIGHT_FAULT)"
  }
}
]])

add_test(NAME vulkan_faults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_vulkan_faults.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/layers)
# RESOURCE_LOCK: two xvfb-run -a at once can race for a display and fail in
# their own clean-up (exit 5), so the Xvfb tests take turns.
set_tests_properties(vulkan_faults PROPERTIES LABELS "cli;gpu" TIMEOUT 600 RESOURCE_LOCK xvfb)
