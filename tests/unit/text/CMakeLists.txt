# Unit tests of xilight::text: outside text made fit for a line of stderr.
xilight_add_unit_test(test_text
  SOURCES
    test_one_line.cpp
  LIBS xilight::text
)
