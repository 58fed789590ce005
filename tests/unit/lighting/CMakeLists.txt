xilight_add_unit_test(test_lighting
  SOURCES
    test_area_light.cpp
    test_area_light_robustness.cpp
    test_hemisphere.cpp
    test_ambient.cpp
    test_light_samples.cpp
    test_brdf.cpp
    test_clearcoat.cpp
    test_sheen.cpp
    test_specular_extensions.cpp
    test_shadow_casting.cpp
  LIBS xilight::lighting
)
