# xilight::graph, the render-graph library. Depends on the Vulkan headers and
# the C++ standard library only: every Vulkan function is loaded through the
# engine's vkGetInstanceProcAddr (VK_NO_PROTOTYPES keeps it that way), so
# engines on volk or their own loader can link it without the renderer.
add_library(xilight_graph
  src/allocator.cpp
  src/barriers.cpp
  src/compile.cpp
  src/cull.cpp
  src/debug.cpp
  src/dependencies.cpp
  src/descriptors.cpp
  src/executable.cpp
  src/formats.cpp
  src/graph.cpp
  src/lifetimes.cpp
  src/memory.cpp
  src/order.cpp
  src/physical.cpp
  src/timestamps.cpp
  src/usage.cpp
  src/validate.cpp
  src/vulkan_functions.cpp
)
add_library(xilight::graph ALIAS xilight_graph)
set_target_properties(xilight_graph PROPERTIES EXPORT_NAME graph OUTPUT_NAME xilight_graph
                      POSITION_INDEPENDENT_CODE ON)
target_compile_features(xilight_graph PUBLIC cxx_std_20)
# What ExecutableOptions::checked_access defaults to, set here and not by the
# NDEBUG of whoever includes the headers: a release engine keeps the check.
option(XILIGHT_GRAPH_CHECKED_ACCESS "PassContext refuses handles a pass did not declare, unless the options say otherwise" ON)
target_compile_definitions(xilight_graph PRIVATE VK_NO_PROTOTYPES
                           XILIGHT_GRAPH_CHECKED_ACCESS=$<IF:$<BOOL:${XILIGHT_GRAPH_CHECKED_ACCESS}>,true,false>)
target_include_directories(xilight_graph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(xilight_graph PUBLIC Vulkan::Headers)

# Install component "graph": `cmake --install <build> --component graph`
# installs the library without the renderer.
install(TARGETS xilight_graph EXPORT xilightGraphTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT graph
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT graph)
install(DIRECTORY include/xilight DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT graph)
