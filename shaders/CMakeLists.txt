# GLSL -> SPIR-V at build time with glslangValidator; each module becomes a
# C header (uint32_t array) that the renderer compiles in, so the binary needs
# no shader files at run time.
set(XILIGHT_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
set(_includes brdf.glsl sheen_albedo_table.glsl material.glsl frame.glsl irradiance.glsl shadow_test.glsl octahedral.glsl probe_layout.glsl bvh.glsl probes.glsl gi_status.glsl gi_hits.glsl indirect_upsample.glsl)
list(TRANSFORM _includes PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

# xilight_shader(SOURCE symbol [DEFINES ...]): shaders/SOURCE -> include/spirv/symbol.h
function(xilight_shader source symbol)
  cmake_parse_arguments(ARG "" "" "DEFINES" ${ARGN})
  set(header ${XILIGHT_SPIRV_DIR}/spirv/${symbol}.h)
  list(TRANSFORM ARG_DEFINES PREPEND -D)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${XILIGHT_SPIRV_DIR}/spirv
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 ${ARG_DEFINES} --vn ${symbol}
            -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${source} ${_includes}
    COMMENT "glslang: ${source} -> ${symbol}"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY XILIGHT_SPIRV_HEADERS ${header})
endfunction()

xilight_shader(shadow.vert shadow_vert DEFINES MASKED=0)
# alphaMode MASK materials' shadows: the same vertices, and a fragment stage that cuts their holes.
xilight_shader(shadow.vert shadow_masked_vert DEFINES MASKED=1)
xilight_shader(shadow_mask.frag shadow_mask_frag)
xilight_shader(combine.comp combine_comp)
xilight_shader(forward.vert forward_vert)
# One forward shader per technique (render::Technique order: TECHNIQUE is its
# index), each with and without the probes' indirect light.
set(_techniques phong hard seed soft pcf pcss)
foreach(technique IN LISTS _techniques)
  list(FIND _techniques ${technique} index)
  xilight_shader(forward.frag forward_frag_${technique} DEFINES TECHNIQUE=${index} PROBES=0)
  xilight_shader(forward.frag forward_frag_${technique}_probes DEFINES TECHNIQUE=${index} PROBES=1)
endforeach()
# Indirect light from probes (engine/render/gi_passes.cpp).
xilight_shader(gi_check.comp gi_check_comp DEFINES EXTRAPOLATE=0)
xilight_shader(gi_check.comp gi_check_extrapolated_comp DEFINES EXTRAPOLATE=1)
xilight_shader(gi_direct.comp gi_direct_comp DEFINES SHADOWS=0)
xilight_shader(gi_direct.comp gi_direct_shadowed_comp DEFINES SHADOWS=1)
xilight_shader(gi_direct.comp gi_direct_soft_comp DEFINES SHADOWS=2)
xilight_shader(gi_relight.comp gi_relight_comp)
xilight_shader(gi_blend.comp gi_blend_comp DEFINES KEEP_CHANGE=0)
xilight_shader(gi_blend.comp gi_blend_kept_comp DEFINES KEEP_CHANGE=1)
xilight_shader(gi_extrapolate.comp gi_extrapolate_comp)
xilight_shader(gi_surface.frag gi_surface_frag)
xilight_shader(gi_gather.comp gi_gather_comp)
xilight_shader(probe_view.vert probe_view_vert)
xilight_shader(probe_view.frag probe_view_frag)
# The viewer's own passes (engine/view): present onto the swapchain, the panel.
xilight_shader(fullscreen.vert fullscreen_vert)
xilight_shader(present.frag present_frag)
xilight_shader(panel.vert panel_vert)
xilight_shader(panel.frag panel_frag)

get_property(_headers GLOBAL PROPERTY XILIGHT_SPIRV_HEADERS)
add_custom_target(xilight_spirv DEPENDS ${_headers})
add_library(xilight_shaders INTERFACE)
add_dependencies(xilight_shaders xilight_spirv)
target_include_directories(xilight_shaders INTERFACE ${XILIGHT_SPIRV_DIR})
