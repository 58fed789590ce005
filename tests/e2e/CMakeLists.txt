# End-to-end tests on the Vulkan device (lavapipe in CI), validation on.
add_executable(test_e2e test_cornell_box.cpp test_frame_plans.cpp test_msaa.cpp test_new_pose.cpp)
target_link_libraries(test_e2e PRIVATE xilight::render GTest::gtest_main)
target_compile_definitions(test_e2e PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_e2e PROPERTIES LABELS e2e DISCOVERY_TIMEOUT 60)
