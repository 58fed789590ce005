# Unit tests of xilight::image: the display transform.
xilight_add_unit_test(test_image
  SOURCES
    test_display.cpp
  LIBS xilight::image PkgConfig::OpenImageIO
)
