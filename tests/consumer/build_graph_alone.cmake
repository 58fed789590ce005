# cmake -P build_graph_alone.cmake: docs/rendergraph.md's two commands that
# build the render-graph library alone, run on a scratch copy of the build:
# no renderer, no tests, and CMake's FindVulkan disabled, so that the Vulkan
# headers' own package is all the library may use (no loader, no GLM,
# OpenImageIO, glslang or GoogleTest).
foreach(var SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "build_graph_alone.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(make_program)
if(NOT "${MAKE_PROGRAM}" STREQUAL "")
  set(make_program -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()

include(${CMAKE_CURRENT_LIST_DIR}/step.cmake)

step("configuring the graph alone"
     ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G ${GENERATOR} ${make_program}
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
     -DXILIGHT_BUILD_RENDERER=OFF -DXILIGHT_BUILD_TESTS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_Vulkan=ON)
step("building the graph alone" ${CMAKE_COMMAND} --build ${WORK_DIR})
file(GLOB_RECURSE built ${WORK_DIR}/*.a ${WORK_DIR}/*.so)
list(TRANSFORM built REPLACE ".*/" "")
if(NOT built STREQUAL "libxilight_graph.a")
  message(FATAL_ERROR "the graph alone should build libxilight_graph.a and nothing else; built: ${built}")
endif()
message(STATUS "built ${built} from the Vulkan headers alone")
