cmake_minimum_required(VERSION 3.25)
project(xilight VERSION 0.1.0 DESCRIPTION "Vulkan renderer and render-graph library" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(XILIGHT_BUILD_RENDERER "Build the renderer binary (needs GLM, tinygltf, OpenImageIO, CLI11, glslang)" ON)
option(XILIGHT_BUILD_TESTS "Build the tests" ON)
option(XILIGHT_BUILD_FUZZERS "Build the libFuzzer target of the glTF loader (clang only; scripts/fuzz.sh)" OFF)
option(XILIGHT_BUILD_BENCHMARKS "Build the render-graph benchmark bench_graph (needs XILIGHT_BUILD_RENDERER)" ON)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Designated initializers leave the rest of a Vulkan struct zeroed on purpose.
  add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O2 misreports std::string code inside libstdc++: concatenation
  # (GCC bug 105329) and string members of designated-initializer temporaries.
  add_compile_options(-Wno-restrict -Wno-maybe-uninitialized)
endif()

include(GNUInstallDirs)
# The render-graph library needs the Vulkan headers only: their own CMake
# package where it is installed (Vulkan-Headers; Debian's libvulkan-dev has
# it), else CMake's FindVulkan, which wants the loader as well.
find_package(VulkanHeaders 1.3 CONFIG QUIET)
if(NOT VulkanHeaders_FOUND)
  find_package(Vulkan 1.3 REQUIRED)
endif()

# The render-graph library: the Vulkan headers and the standard library only.
add_subdirectory(engine/graph)

if(XILIGHT_BUILD_RENDERER)
  find_package(Vulkan 1.3 REQUIRED)  # the loader, for the renderer's own Vulkan calls
  find_package(glm CONFIG REQUIRED)
  find_package(TinyGLTF CONFIG REQUIRED)
  # Debian 12's OpenImageIO CMake package points at OpenCV headers and the
  # oiio tools it does not depend on; its pkg-config file is self-contained.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
  find_package(CLI11 CONFIG REQUIRED)
  find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
  find_package(glfw3 CONFIG REQUIRED)
  add_subdirectory(shaders)
  add_subdirectory(engine/text)
  add_subdirectory(engine/gpu)
  add_subdirectory(engine/scene)
  add_subdirectory(engine/lighting)
  add_subdirectory(engine/gi)
  add_subdirectory(engine/image)
  add_subdirectory(engine/diff)
  add_subdirectory(engine/render)
  add_subdirectory(engine/view)
  add_subdirectory(engine/app)
endif()

if(XILIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(XILIGHT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(XILIGHT_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)  # benchmarks write numbers; they are not tests
endif()

add_subdirectory(cmake)
