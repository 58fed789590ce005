# The renderer: the thesis's techniques as a render graph on xilight::graph.
add_library(xilight_render STATIC
  camera_pose.cpp
  cascades.cpp
  frame_graph.cpp
  frame_uniforms.cpp
  gi_gather.cpp
  gi_passes.cpp
  light_coverage.cpp
  light_view.cpp
  light_views.cpp
  material_set.cpp
  pipelines.cpp
  probe_state.cpp
  probe_volume.cpp
  renderer.cpp
  scene_buffers.cpp
  settings.cpp
  shadow_passes.cpp
)
add_library(xilight::render ALIAS xilight_render)
target_include_directories(xilight_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight_render
  # xilight_shaders: pipelines.hpp's ShaderCode is sized by spirv/variants.h.
  PUBLIC xilight::gpu xilight::scene xilight::lighting xilight::gi glm::glm xilight_shaders)
