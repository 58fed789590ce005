# The xilight binary.
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(xilight main.cpp devices_command.cpp diff_command.cpp render_command.cpp stats.cpp)
target_include_directories(xilight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight PRIVATE xilight::render xilight::image CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS xilight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
