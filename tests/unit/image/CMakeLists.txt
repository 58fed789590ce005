# Unit tests of xilight::image: comparing images (xilight diff's library), the display transform.
xilight_add_unit_test(test_image
  SOURCES
    test_diff.cpp
    test_display.cpp
  LIBS xilight::image PkgConfig::OpenImageIO
)
