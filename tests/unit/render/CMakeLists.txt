# Unit tests of xilight::render's CPU fitting: no Vulkan device is created.
xilight_add_unit_test(test_render_unit
  SOURCES
    test_cascades.cpp
    test_light_views.cpp
    test_material_block.cpp
  LIBS xilight::render
)
