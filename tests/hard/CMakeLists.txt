# Hard cases of numerical stability (issue 6, docs/robustness.md): the scenes
# of scenes/hard/ rendered in-process on the Vulkan device with the
# validation layers on. Each test prints the property it checks and its
# measured margin (ctest --verbose, or Testing/Temporary/LastTest.log).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(test_hard
  ground_truth.cpp
  hard_case.cpp
  test_contact.cpp
  test_degenerate.cpp
  test_depth_range.cpp
  test_grazing.cpp
  test_indirect_light.cpp
  test_large_scene.cpp
  test_light_placement.cpp
  test_light_size.cpp
  test_occluders.cpp
  test_parameter_extremes.cpp
  test_scale.cpp
  test_seams.cpp
  test_several_lights.cpp
  test_shadow_casting.cpp
  test_soft_shadows.cpp
  test_textures.cpp
  test_unlit.cpp
)
target_link_libraries(test_hard PRIVATE xilight::render xilight::image GTest::gtest_main)
target_compile_definitions(test_hard PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_hard PROPERTIES LABELS hard DISCOVERY_TIMEOUT 60)

# Scenes far from their origin (issue 29): 30 renders of whole scenes with the default frame. The
# sanitizer preset leaves them out by name (CMakePresets.json): the loader's render space they test
# runs under the sanitizers in tests/unit/scene/test_render_space.cpp.
add_executable(test_far_from_origin ground_truth.cpp hard_case.cpp test_far_from_origin.cpp)
target_link_libraries(test_far_from_origin PRIVATE xilight::render xilight::image xilight_test_support GTest::gtest_main)
target_compile_definitions(test_far_from_origin PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_far_from_origin PROPERTIES LABELS hard DISCOVERY_TIMEOUT 60)
# test_far_from_origin.cpp compares images under the golden tests' tolerance: its one definition.
include(${PROJECT_SOURCE_DIR}/cmake/XilightGoldenTest.cmake)
foreach(flag fail failpercent psnr-min)
  list(FIND XILIGHT_GOLDEN_TOLERANCE --${flag} at)
  math(EXPR at "${at} + 1")
  list(GET XILIGHT_GOLDEN_TOLERANCE ${at} value)
  string(TOUPPER "${flag}" name)
  string(REPLACE "-" "_" name "${name}")
  string(REPLACE "FAILPERCENT" "FAIL_PERCENT" name "${name}")
  target_compile_definitions(test_far_from_origin PRIVATE XILIGHT_GOLDEN_${name}=${value})
endforeach()

add_test(NAME hard_scenes_are_up_to_date
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/make_hard_scenes.py" --check)
set_tests_properties(hard_scenes_are_up_to_date PROPERTIES LABELS hard)
# The indirect light's evaluation scenes (scenes/gi/) are generated too.
add_test(NAME gi_scenes_are_up_to_date
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/make_gi_scenes.py" --check)
set_tests_properties(gi_scenes_are_up_to_date PROPERTIES LABELS hard)
add_test(NAME seam_scenes_are_up_to_date
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/make_seam_scenes.py" --check)
set_tests_properties(seam_scenes_are_up_to_date PROPERTIES LABELS hard)

# The leak scenes (scenes/leak/, generated): each dark room against a path-traced truth (Mitsuba, the
# references cached in build/references beside the presets' build folders, so that every preset shares
# them; about three minutes the first time). --max-spp bounds the darkest scene's truth at about 4% noise,
# enough for the targets' 25%.
add_test(NAME leak_scenes_are_up_to_date
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/make_leak_scenes.py" --check)
set_tests_properties(leak_scenes_are_up_to_date PROPERTIES LABELS hard)
add_test(NAME leak_ratios
         COMMAND bash -c "python=$(bash \"$1/scripts/python-env.sh\") && shift && exec \"$python\" \"$@\""
                 leak_ratios ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scripts/leak_ratios.py --check --max-spp 1152
                 --xilight $<TARGET_FILE:xilight> --cache ${PROJECT_SOURCE_DIR}/build/references)
# The longest test: COST starts it first, beside the others, not alone at the end.
set_tests_properties(leak_ratios PROPERTIES LABELS "hard;python" FIXTURES_REQUIRED python_env TIMEOUT 1200 COST 10000)
