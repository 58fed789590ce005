find_package(GTest REQUIRED)
include(GoogleTest)

# xilight_add_unit_test(NAME SOURCES... LIBS libs...): a GoogleTest binary
# whose cases are registered with CTest one by one (label "unit").
function(xilight_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit/graph)
add_subdirectory(consumer)
if(XILIGHT_BUILD_RENDERER)
  add_subdirectory(gpu)
  add_subdirectory(unit/scene)
  add_subdirectory(unit/lighting)
  add_subdirectory(unit/image)
  add_subdirectory(e2e)
  add_subdirectory(cli)
  add_subdirectory(golden)
  add_subdirectory(view)
endif()
