# Unit tests of xilight::render's CPU fitting, of its structs against the
# shaders' SPIR-V and of the frame it declares: no Vulkan device is created.
xilight_add_unit_test(test_render_unit
  SOURCES
    test_cascades.cpp
    test_frame_plan.cpp
    test_light_views.cpp
    test_material_block.cpp
    test_options.cpp
    test_uniform_layout.cpp
  LIBS xilight::render
)
target_compile_definitions(test_render_unit PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
