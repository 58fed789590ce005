# xilight::gi: what indirect light needs that does not need a GPU: the probe
# grid fitted to the scene, the fixed ray directions, the scene's triangle BVH,
# the one-time capture of what every probe sees (relocation and
# classification included), the probes around each hit that see it, the
# triangles of each probe cell for the frame's visibility tests, and the fixed
# weights that blend the rays into irradiance. The passes that relight
# and blend the probes every update are in engine/render (frame/probe_updates.cpp).
add_library(xilight_gi STATIC
  bvh.cpp
  cell_bvhs.cpp
  octahedral.cpp
  probe_blend.cpp
  probe_capture.cpp
  probe_grid.cpp
  probe_weights.cpp
  scene_bvh.cpp
)
add_library(xilight::gi ALIAS xilight_gi)
# octahedral.cpp and probe_atlas.hpp compile shaders/octahedral.glsl and
# probe_atlas.glsl as C++, so users of the header need the shaders folder too.
target_include_directories(xilight_gi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/shaders)
target_compile_features(xilight_gi PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(xilight_gi PUBLIC glm::glm PRIVATE Threads::Threads)
