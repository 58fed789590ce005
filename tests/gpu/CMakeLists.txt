# GPU tests of the render graph: real graphs on a Vulkan 1.3 device (Mesa
# lavapipe without a GPU) under validation and synchronization validation.
# They skip themselves when no device can be created. Labels: unit, gpu.

# Test shaders, compiled to SPIR-V C headers: shaders/NAME.STAGE becomes
# test_spirv/NAME.STAGE.h defining `const uint32_t NAME_STAGE[]`.
set(gpu_test_shaders
  add_coords.comp add_coords_3d.comp combine.comp constant.frag cube_faces.comp fill.comp fill_layer.comp
  forward.frag fullscreen.vert image_to_buffer.comp step.comp uniform_to_buffer.comp)
set(gpu_test_shader_headers)
foreach(shader IN LISTS gpu_test_shaders)
  string(REPLACE "." "_" symbol ${shader})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader})
  set(header ${CMAKE_CURRENT_BINARY_DIR}/test_spirv/${shader}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/test_spirv
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --vn ${symbol} -o ${header} ${source}
    DEPENDS ${source}
    COMMENT "Compiling test shader ${shader} to SPIR-V"
    VERBATIM)
  list(APPEND gpu_test_shader_headers ${header})
endforeach()

xilight_add_unit_test(test_graph_gpu
  SOURCES support.cpp test_clear_compute.cpp test_imported_image.cpp test_aliasing.cpp test_shadow_frame.cpp
          test_persistent.cpp test_image_types.cpp test_frames_in_flight.cpp
          test_tracked_import.cpp test_refusals.cpp test_rebind_reuse.cpp
          test_hooks.cpp test_texture.cpp test_failed_record.cpp test_conditional.cpp
          ${gpu_test_shader_headers}
  LIBS xilight::gpu)
target_include_directories(test_graph_gpu PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# <vk_mem_alloc.h> for xilight/graph/vma_allocator.hpp: a stand-in of VMA's
# interface (Debian 12 has no VMA package), ahead of any installed one.
target_include_directories(test_graph_gpu BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/vma_stand_in)

# Every test discovered in this directory also gets the label "gpu"
# (`ctest -L gpu`, or `-LE gpu` to leave them out).
set_property(DIRECTORY APPEND PROPERTY LABELS gpu)
