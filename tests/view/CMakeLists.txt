# The viewer: its GPU-free pieces (unit), and a scripted session in a real
# window under Xvfb on the Vulkan device (lavapipe without a GPU).
xilight_add_unit_test(test_view SOURCES test_view_unit.cpp test_shader_variants.cpp LIBS xilight::view)
target_compile_definitions(test_view PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # docs/viewer.md, shaders/

add_test(NAME view_session
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_view_session.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
# 77: no display server can be started, or no Vulkan device.
set_tests_properties(view_session PROPERTIES LABELS "view;gpu" SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK xvfb)

# The camera and light options of `render`, and `view`'s command-line errors.
add_test(NAME view_options
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_view_options.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(view_options PROPERTIES LABELS "view;cli")

# The panel's layout, headless: Dear ImGui without a window system.
pkg_check_modules(imgui_for_tests REQUIRED IMPORTED_TARGET imgui)
xilight_add_unit_test(test_panel SOURCES test_panel.cpp LIBS xilight::view PkgConfig::imgui_for_tests glfw)
