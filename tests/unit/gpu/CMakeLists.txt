# Unit tests of xilight::gpu's pure logic: no Vulkan device is created.
xilight_add_unit_test(test_gpu_unit
  SOURCES
    test_sampler_settings.cpp
  LIBS xilight::gpu
)
