# Vulkan set-up shared by the renderer and the GPU tests: instance, device
# choice, validation layers, buffers, images, textures and samplers, shader modules.
add_library(xilight_gpu STATIC buffer.cpp context.cpp image.cpp layouts.cpp sampler.cpp sampler_settings.cpp shader.cpp
            texture.cpp)
add_library(xilight::gpu ALIAS xilight_gpu)
target_include_directories(xilight_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(xilight_gpu PUBLIC xilight::graph Vulkan::Vulkan PRIVATE xilight::text)
