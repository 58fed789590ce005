# The installed CMake package: find_package(xilight CONFIG REQUIRED COMPONENTS graph)
include(CMakePackageConfigHelpers)
set(XILIGHT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/xilight)

install(EXPORT xilightGraphTargets NAMESPACE xilight:: DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT graph)
configure_package_config_file(xilightConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/xilightConfig.cmake
                              INSTALL_DESTINATION ${XILIGHT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/xilightConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/xilightConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/xilightConfigVersion.cmake
        DESTINATION ${XILIGHT_CMAKE_DIR} COMPONENT graph)
