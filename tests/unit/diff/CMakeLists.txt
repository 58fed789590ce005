# Unit tests of xilight::diff: comparing images (xilight diff's library).
xilight_add_unit_test(test_diff SOURCES test_diff.cpp LIBS xilight::diff PkgConfig::OpenImageIO)
