# Comparing images for CI (xilight diff): OpenImageIO's metrics, a verdict
# under idiff-style tolerances, the difference and heatmap images and the
# HTML report. Apart from xilight::image, so that decoding a scene's textures
# does not bring the diff tool with it.
add_library(xilight_diff STATIC diff.cpp diff_report.cpp)
add_library(xilight::diff ALIAS xilight_diff)
target_include_directories(xilight_diff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight_diff PUBLIC xilight::image glm::glm PRIVATE PkgConfig::OpenImageIO)
