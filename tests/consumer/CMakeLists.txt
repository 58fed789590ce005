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

# Programs that make their own instance and device (the loader through
# dlopen, no Vulkan symbol linked) and run graphs on it under validation:
# issue 12's frame program and the device examples of docs/rendergraph.md.
add_test(NAME package_device_consumer
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DCOMPONENT=graph
          -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/device_project
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_device_consumer
          "-DGENERATOR=${CMAKE_GENERATOR}"
          -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          -DCONFIG=$<CONFIG>
          -DRUN=frames,compute_example,persistent_example
          -DNO_VULKAN_SYMBOLS=ON
          -DNM=${CMAKE_NM}
          -DCONSUMER_DEFINES=-DXILIGHT_TEST_SHADERS=${PROJECT_SOURCE_DIR}/tests/gpu/shaders
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package_device_consumer PROPERTIES LABELS "package;gpu" TIMEOUT 600
                     SKIP_REGULAR_EXPRESSION "xilight-consumer-skipped")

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

# The render-graph library builds on its own, from the Vulkan headers alone,
# with the two commands docs/rendergraph.md gives.
add_test(NAME graph_alone
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/graph_alone
          "-DGENERATOR=${CMAKE_GENERATOR}"
          -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_graph_alone.cmake)
set_tests_properties(graph_alone PROPERTIES LABELS package TIMEOUT 600)
