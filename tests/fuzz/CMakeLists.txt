# The libFuzzer target for the glTF loader (XILIGHT_BUILD_FUZZERS, clang only;
# scripts/fuzz.sh builds and runs it). The loader's sources and tinygltf are
# compiled into the target itself, so every one of them is instrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "XILIGHT_BUILD_FUZZERS needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()
if(NOT TARGET xilight_scene)
  message(FATAL_ERROR "XILIGHT_BUILD_FUZZERS needs XILIGHT_BUILD_RENDERER (the scene loader)")
endif()
find_package(nlohmann_json CONFIG REQUIRED)
find_package(draco CONFIG REQUIRED)  # gltf_draco.cpp decodes with libdraco, which is not instrumented
find_package(meshoptimizer CONFIG REQUIRED)  # gltf_meshopt.cpp, with libmeshoptimizer (not instrumented either)

get_target_property(scene_sources xilight_scene SOURCES)
get_target_property(scene_dir xilight_scene SOURCE_DIR)
list(TRANSFORM scene_sources PREPEND "${scene_dir}/")

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_executable(fuzz_load_gltf fuzz_load_gltf.cpp tinygltf_implementation.cpp ${scene_sources})
target_include_directories(fuzz_load_gltf PRIVATE "${scene_dir}/..")
# Every file sees tinygltf the same way (its inline constructor depends on these).
target_compile_definitions(fuzz_load_gltf PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
# Textures are decoded by xilight::image (OpenImageIO), linked as it is built.
target_link_libraries(fuzz_load_gltf PRIVATE glm::glm nlohmann_json::nlohmann_json draco::draco
                      meshoptimizer::meshoptimizer xilight::image)
target_compile_options(fuzz_load_gltf PRIVATE ${fuzz_flags})
target_link_options(fuzz_load_gltf PRIVATE ${fuzz_flags})
