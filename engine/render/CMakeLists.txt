# The renderer: the thesis's techniques as a render graph on xilight::graph.
# The frame's features are every source in frame/: a new feature is new
# files there, registered in frame.cpp or, a debug view, in debug_views.cpp.
file(GLOB frame_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/frame/*.cpp)
add_library(xilight_render STATIC
  ${frame_sources}
  camera_pose.cpp
  cascades.cpp
  frame_uniforms.cpp
  light_coverage.cpp
  light_view.cpp
  light_views.cpp
  material_set.cpp
  options.cpp
  pipelines.cpp
  probe_state.cpp
  probe_volume.cpp
  renderer.cpp
  samplers.cpp
  scene_buffers.cpp
  settings.cpp
)
add_library(xilight::render ALIAS xilight_render)
target_include_directories(xilight_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight_render
  # xilight_shaders: pipelines.hpp's ShaderCode is sized by spirv/variants.h.
  PUBLIC xilight::gpu xilight::scene xilight::lighting xilight::gi glm::glm xilight_shaders)
