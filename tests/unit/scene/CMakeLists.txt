# Unit tests of xilight::scene: the glTF loader, the camera matrices and the
# committed Cornell box file.
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(meshoptimizer CONFIG REQUIRED)  # the meshopt tests compress with its encoders

get_filename_component(xilight_source_dir "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)

xilight_add_unit_test(test_scene
  SOURCES
    gltf_builder.cpp
    test_camera.cpp
    test_cornell_box.cpp
    test_default_framing.cpp
    test_loader_animation.cpp
    test_loader_contents.cpp
    test_loader_data_uris.cpp
    test_loader_errors.cpp
    test_loader_geometry.cpp
    test_loader_lights_cameras.cpp
    test_loader_limits.cpp
    test_loader_meshopt.cpp
    test_loader_quantization.cpp
    test_loader_textures.cpp
    test_png.cpp
    test_primitive_modes.cpp
    test_render_space.cpp
    test_specular_glossiness.cpp
  LIBS xilight::scene nlohmann_json::nlohmann_json meshoptimizer::meshoptimizer xilight_test_support
)
# Tests read scenes/cornell_box.gltf and tests/data/gltf/ from the source tree.
target_compile_definitions(test_scene PRIVATE XILIGHT_SOURCE_DIR="${xilight_source_dir}")

add_test(NAME cornell_box_gltf_is_up_to_date
         COMMAND "${Python3_EXECUTABLE}" "${xilight_source_dir}/scripts/make_cornell_box.py" --check)
set_tests_properties(cornell_box_gltf_is_up_to_date PROPERTIES LABELS unit)
