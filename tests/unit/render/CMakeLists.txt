# Unit tests of xilight::render's CPU fitting and of its structs against the
# shaders' SPIR-V: no Vulkan device is created.
xilight_add_unit_test(test_render_unit
  SOURCES
    test_cascades.cpp
    test_light_views.cpp
    test_material_block.cpp
    test_uniform_layout.cpp
  LIBS xilight::render
)
