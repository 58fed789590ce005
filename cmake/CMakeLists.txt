# The installed CMake package:
#   find_package(xilight CONFIG REQUIRED COMPONENTS graph)   the render-graph library
#   find_package(xilight CONFIG REQUIRED COMPONENTS tools)   the xilight binary and
#                                                           xilight_add_golden_test()
# Each component installs on its own: cmake --install BUILD --component graph|tools
include(CMakePackageConfigHelpers)
set(XILIGHT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/xilight)

configure_package_config_file(xilightConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/xilightConfig.cmake
                              INSTALL_DESTINATION ${XILIGHT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/xilightConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
set(package_files ${CMAKE_CURRENT_BINARY_DIR}/xilightConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/xilightConfigVersion.cmake)

install(EXPORT xilightGraphTargets NAMESPACE xilight:: DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT graph)
install(FILES ${package_files} DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT graph)

if(TARGET xilight)
  install(EXPORT xilightToolsTargets NAMESPACE xilight:: DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT tools)
  install(FILES ${package_files} XilightGoldenTest.cmake DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT tools)
  install(PROGRAMS xilight-golden-test.sh DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT tools)
endif()
