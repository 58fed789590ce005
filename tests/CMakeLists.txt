find_package(GTest REQUIRED)
include(GoogleTest)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})  # no_device.hpp, shared by every test folder

# xilight_add_unit_test(NAME SOURCES... LIBS libs...): a GoogleTest binary
# whose cases are registered with CTest one by one (label "unit").
function(xilight_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

# Code the test binaries share (support/): not a test itself.
add_library(xilight_test_support STATIC support/base64.cpp)
xilight_add_unit_test(test_support SOURCES support/test_base64.cpp LIBS xilight_test_support)

add_subdirectory(unit/graph)
add_subdirectory(consumer)
add_subdirectory(docs)
if(XILIGHT_BUILD_RENDERER)
  add_subdirectory(gpu)
  add_subdirectory(unit/gpu)
  add_subdirectory(unit/scene)
  add_subdirectory(unit/lighting)
  add_subdirectory(unit/gi)
  add_subdirectory(unit/render)
  add_subdirectory(unit/image)
  add_subdirectory(unit/diff)
  add_subdirectory(unit/text)
  add_subdirectory(e2e)
  add_subdirectory(cli)
  add_subdirectory(golden)
  add_subdirectory(view)
  add_subdirectory(python)
  add_subdirectory(hard)
  add_subdirectory(malformed)
  add_subdirectory(fault)
endif()
