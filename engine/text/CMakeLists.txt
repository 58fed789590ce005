# xilight::text: text from outside, made fit for a line of stderr.
add_library(xilight_text STATIC one_line.cpp)
add_library(xilight::text ALIAS xilight_text)
target_include_directories(xilight_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
