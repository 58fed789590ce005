# Image files: writing renders (PNG, EXR, JPEG, TIFF, HDR) with OpenImageIO,
# atomically, into files, through links or into streams; decoding textures;
# the display transform. Comparing images is engine/diff's.
add_library(xilight_image STATIC atomic_file.cpp captured_stderr.cpp display.cpp image_format.cpp texture_decode.cpp image_io.cpp output_target.cpp)
add_library(xilight::image ALIAS xilight_image)
target_include_directories(xilight_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight_image PUBLIC glm::glm PRIVATE PkgConfig::OpenImageIO)
