# The installed package works for a project outside this tree: install the
# "graph" component of this build into a scratch prefix, then configure,
# build and run tests/consumer/project against it with
# find_package(xilight CONFIG REQUIRED COMPONENTS graph).
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DCOMPONENT=graph
          -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
          "-DGENERATOR=${CMAKE_GENERATOR}"
          -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -DCONFIG=$<CONFIG>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES LABELS package TIMEOUT 600)

# The tools component: a project that only installs the xilight binary and
# uses xilight_add_golden_test() in its own CTest suite.
if(TARGET xilight)
  add_test(NAME package_golden_consumer
    COMMAND ${CMAKE_COMMAND}
            -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DCOMPONENT=tools
            -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/golden_project
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_golden_consumer
            "-DGENERATOR=${CMAKE_GENERATOR}"
            -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
            -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
            -DCONFIG=$<CONFIG>
            -DRUN_CTEST=ON
            -DCONSUMER_DEFINES=-DXILIGHT_SCENE=${PROJECT_SOURCE_DIR}/scenes/cornell_box.gltf
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(package_golden_consumer PROPERTIES LABELS package TIMEOUT 600)
endif()
