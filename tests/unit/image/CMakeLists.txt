# Unit tests of xilight::image: comparing images (xilight diff's library).
xilight_add_unit_test(test_image
  SOURCES
    test_diff.cpp
  LIBS xilight::image PkgConfig::OpenImageIO
)
