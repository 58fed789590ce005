# Malformed scenes, bad paths and bad options through `xilight render`
# (issue 6): one-line errors, documented exit codes, no crash, no hang, and
# existing outputs left alone. The corpus is expected.tsv and fuzz/.
add_test(NAME malformed_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_malformed.sh $<TARGET_FILE:xilight> ${PROJECT_SOURCE_DIR})
set_tests_properties(malformed_input PROPERTIES LABELS cli TIMEOUT 600)
