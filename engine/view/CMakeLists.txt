# The interactive viewer (`xilight view`): GLFW window and swapchain, the
# panel (Dear ImGui core and GLFW back end; its own Vulkan renderer), scripted
# events, screenshots and shader hot reload (glslang library).
find_package(Threads REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)  # glslang::SPIRV links it by name
find_package(glslang CONFIG REQUIRED)
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)

add_library(xilight_view STATIC
  camera_control.cpp
  controls.cpp
  frame_sync.cpp
  glsl_compiler.cpp
  panel.cpp
  panel_contents.cpp
  panel_renderer.cpp
  present_pass.cpp
  render_command_line.cpp
  screen_pipeline.cpp
  screenshot.cpp
  script.cpp
  shader_reload.cpp
  swapchain.cpp
  technique_knobs.cpp
  viewer.cpp
  window.cpp
  window_capture.cpp
)
add_library(xilight::view ALIAS xilight_view)
target_include_directories(xilight_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight_view
  PUBLIC xilight::render xilight::image
  # glfw after ImGui: its GLFW back end is in the static libimgui.a.
  PRIVATE xilight::text xilight_shaders glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits PkgConfig::imgui glfw)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Debian's glslang is built without RTTI, which UBSan's vptr check needs.
  set_source_files_properties(glsl_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
