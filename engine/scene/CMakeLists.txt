# xilight::scene: scene data structures and the glTF loader.
#
# tinygltf: Debian's libtinygltf-dev ships the implementation as a shared
# library (imported target TinyGLTF::TinyGLTF, with stb_image built in), so no
# source file here defines TINYGLTF_IMPLEMENTATION. The loader installs its own
# image callback, which keeps the encoded bytes: xilight::image decodes them
# with OpenImageIO (gltf_textures.cpp).
add_library(xilight_scene STATIC
  area_light.cpp
  camera.cpp
  gltf_accessor.cpp
  gltf_animation.cpp
  gltf_data_uri.cpp
  gltf_deformation.cpp
  gltf_document.cpp
  gltf_draco.cpp
  gltf_extensions.cpp
  gltf_file_contents.cpp
  gltf_loader.cpp
  gltf_material.cpp
  gltf_meshopt.cpp
  gltf_node_objects.cpp
  gltf_nodes.cpp
  gltf_schema.cpp
  gltf_specular_glossiness.cpp
  gltf_textures.cpp
  primitive_modes.cpp
  render_space.cpp
  scene_defaults.cpp
  specular_glossiness.cpp
  world_primitive.cpp
)
add_library(xilight::scene ALIAS xilight_scene)
find_package(nlohmann_json CONFIG REQUIRED)  # the JSON tinygltf itself parses with
find_package(draco CONFIG REQUIRED)          # KHR_draco_mesh_compression (Debian's libdraco-dev)
find_package(meshoptimizer CONFIG REQUIRED)  # EXT_meshopt_compression (Debian's libmeshoptimizer-dev)

target_include_directories(xilight_scene PUBLIC "${CMAKE_CURRENT_LIST_DIR}/..")
target_compile_features(xilight_scene PUBLIC cxx_std_20)
target_link_libraries(xilight_scene
  PUBLIC glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json draco::draco meshoptimizer::meshoptimizer xilight::image
)
