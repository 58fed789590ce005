# Every Markdown page: links resolve inside the repository, and no page
# tells how it was written.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
                                 --pending ${CMAKE_CURRENT_SOURCE_DIR}/pending.txt)
set_tests_properties(docs_links PROPERTIES LABELS docs)
