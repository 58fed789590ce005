# Programs outside the xilight tree that run the render graph on a device of
# their own, built against the installed package (tests/consumer/run_consumer.cmake):
#   frames              issue 12's "done when" program
#   compute_example     the compute example of docs/rendergraph.md
#   persistent_example  the persistent-resource example of docs/rendergraph.md
# None links a Vulkan symbol: the loader is opened with dlopen and every
# function comes from its vkGetInstanceProcAddr (VK_NO_PROTOTYPES).
cmake_minimum_required(VERSION 3.25)
project(xilight_device_consumer LANGUAGES CXX)

find_package(xilight CONFIG REQUIRED COMPONENTS graph)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# The frame program reuses the GPU tests' shaders of the xilight tree.
set(XILIGHT_TEST_SHADERS "" CACHE PATH "tests/gpu/shaders of the xilight tree")
if(NOT IS_DIRECTORY "${XILIGHT_TEST_SHADERS}")
  message(FATAL_ERROR "XILIGHT_TEST_SHADERS must name tests/gpu/shaders (got '${XILIGHT_TEST_SHADERS}')")
endif()

# spirv/NAME.STAGE.h defining `const uint32_t NAME_STAGE[]`.
function(spirv_header out source)
  get_filename_component(name ${source} NAME)
  string(REPLACE "." "_" symbol ${name})
  set(header ${CMAKE_CURRENT_BINARY_DIR}/spirv/${name}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/spirv
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --vn ${symbol} -o ${header} ${source}
    DEPENDS ${source} VERBATIM)
  set(${out} ${${out}} ${header} PARENT_SCOPE)
endfunction()

set(frame_shaders)
foreach(shader fullscreen.vert constant.frag cube_faces.comp add_coords_3d.comp fill_layer.comp)
  spirv_header(frame_shaders ${XILIGHT_TEST_SHADERS}/${shader})
endforeach()
set(example_shaders)
foreach(shader generate.comp square.comp accumulate.comp)
  spirv_header(example_shaders ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader})
endforeach()

# The engine side: loader, instance, device, pipelines. Not part of the graph.
add_library(engine_side STATIC loader.cpp device.cpp pipelines.cpp)
target_compile_definitions(engine_side PUBLIC VK_NO_PROTOTYPES)
target_compile_features(engine_side PUBLIC cxx_std_20)
target_link_libraries(engine_side PUBLIC xilight::graph ${CMAKE_DL_LIBS})

foreach(program frames compute_example persistent_example)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE engine_side)
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  # The generated headers use uint32_t without including anything.
  target_compile_options(${program} PRIVATE -include cstdint)
endforeach()
target_sources(frames PRIVATE ${frame_shaders})
target_sources(compute_example PRIVATE ${example_shaders})
target_sources(persistent_example PRIVATE ${example_shaders})
