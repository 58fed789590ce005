# The xilight binary.
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(xilight main.cpp console.cpp devices_command.cpp diff_command.cpp camera_options.cpp diff_json.cpp failure.cpp
               idiff_spellings.cpp info_command.cpp option_checks.cpp path_checks.cpp progress.cpp render_command.cpp render_report.cpp stats.cpp
               view_command.cpp)
target_include_directories(xilight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight PRIVATE xilight::render xilight::image xilight::diff xilight::view xilight::text CLI11::CLI11 nlohmann_json::nlohmann_json)
# `view` hot-reloads from the source tree's shaders when they are there.
target_compile_definitions(xilight PRIVATE XILIGHT_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
# `xilight --version` prints the version of project() in the top CMakeLists.txt,
# the one the installed package's xilightConfigVersion.cmake carries too.
target_compile_definitions(xilight PRIVATE XILIGHT_VERSION="${PROJECT_VERSION}")
# Install component "tools": the binary, for other projects' golden-image tests.
install(TARGETS xilight EXPORT xilightToolsTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
