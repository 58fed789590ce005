# The command line: exit codes, error messages, atomic outputs.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli PROPERTIES LABELS cli)

# xilight diff: exit codes, the summary line, the JSON, heatmap and difference files.
add_test(NAME cli_diff COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_diff.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_diff PROPERTIES LABELS cli)

# Outputs through links, "-", FIFOs and devices; every image format.
add_test(NAME cli_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_outputs.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_outputs PROPERTIES LABELS cli)

# The command lines of idiff's documentation, against xilight diff and idiff.
add_test(NAME cli_idiff COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_idiff.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_idiff PROPERTIES LABELS cli)

# --version, -q, -v, the progress line, diff --html, and cmake --install.
add_test(NAME cli_console COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_console.sh $<TARGET_FILE:xilight>
                                  ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli_console PROPERTIES LABELS cli TIMEOUT 300)

# The default three-quarter view, --fit, --camera-position alone.
add_test(NAME cli_framing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_framing.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_framing PROPERTIES LABELS cli)

# --exposure and --tonemap shape PNG and JPEG only; the default curve follows the scene's lights.
add_test(NAME cli_display COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_display.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_display PROPERTIES LABELS cli)

# glTF models at default options: textures, materials, the default light; a broken texture.
add_test(NAME cli_models COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_models.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_models PROPERTIES LABELS cli)
# Every glTF file of Debian's assimp-testmodels renders or fails with one line; a table of outcomes.
include(${PROJECT_SOURCE_DIR}/cmake/XilightGoldenTest.cmake)
add_test(NAME cli_khronos_samples
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_khronos_samples.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR}
                 ${XILIGHT_GOLDEN_TOLERANCE})
# The sanitizer preset leaves it out by name (CMakePresets.json): the loader runs under the sanitizers
# in the unit tests, malformed_input and the fuzzer.
set_tests_properties(cli_khronos_samples PROPERTIES LABELS cli TIMEOUT 900)

# xilight info: cameras, lights, materials, extensions, animations and triangles, without a Vulkan driver.
add_test(NAME cli_info COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_info.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_info PROPERTIES LABELS cli)
