# Physically based CPU reference for the lighting formulas the shaders use:
# polygon form factors, hemisphere sample sets, points over area lights, the
# default ambient term, whether a light can cast a shadow.
add_library(xilight_lighting STATIC
  area_light.cpp
  hemisphere.cpp
  ambient.cpp
  light_samples.cpp
  shadow_casting.cpp
)
add_library(xilight::lighting ALIAS xilight_lighting)

# Includes "lighting/..." and the header-only "scene/scene.hpp" from engine/;
# xilight_scene is deliberately not linked (only its data types are used).
target_include_directories(xilight_lighting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# lighting/brdf.hpp compiles shaders/brdf.glsl as C++ (one BRDF for the
# shader and the CPU), so its users need the shaders folder too.
target_include_directories(xilight_lighting PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
target_compile_features(xilight_lighting PUBLIC cxx_std_20)
target_link_libraries(xilight_lighting PUBLIC glm::glm)
