# End-to-end tests on the Vulkan device (lavapipe in CI), validation on.
# Every test_*.cpp here: a new test file needs no list.
file(GLOB e2e_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_e2e ${e2e_tests})
target_link_libraries(test_e2e PRIVATE xilight::render GTest::gtest_main)
target_compile_definitions(test_e2e PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_e2e PROPERTIES LABELS e2e DISCOVERY_TIMEOUT 60)
