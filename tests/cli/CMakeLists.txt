# The command line: exit codes, error messages, atomic outputs.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli PROPERTIES LABELS cli)

# xilight diff: exit codes, the summary line, the JSON, heatmap and difference files.
add_test(NAME cli_diff COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_diff.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_diff PROPERTIES LABELS cli)
