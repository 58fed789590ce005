xilight_add_unit_test(test_gi
  SOURCES test_octahedral.cpp test_probe_grid.cpp test_bvh.cpp test_probe_capture.cpp test_cell_bvhs.cpp test_probe_blend.cpp
  LIBS xilight::gi)
