# bench_graph: CPU time of compile() and ExecutableGraph::record() for
# graphs of 4, 64 and 1024 passes. A benchmark, not a test: run it by hand,
#   bench_graph [--repeats N] [--json FILE]
# It needs xilight::gpu (XILIGHT_BUILD_RENDERER) for the Vulkan device.
if(NOT TARGET xilight::gpu)
  message(STATUS "bench_graph is not built: it needs xilight::gpu (XILIGHT_BUILD_RENDERER=ON)")
  return()
endif()
add_executable(bench_graph bench_graph.cpp)
target_link_libraries(bench_graph PRIVATE xilight::gpu)

# bench_shadow_casting: the start-up cost of proving a light shadows nothing
# (engine/lighting/shadow_casting.cpp), worst case, 256 to 4096 triangles:
#   bench_shadow_casting [--repeats N]
add_executable(bench_shadow_casting bench_shadow_casting.cpp)
target_link_libraries(bench_shadow_casting PRIVATE xilight::lighting)
