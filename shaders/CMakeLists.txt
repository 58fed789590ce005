# GLSL -> SPIR-V at build time with glslangValidator; each module becomes a
# C header (uint32_t array) that the renderer compiles in, so the binary needs
# no shader files at run time.
set(XILIGHT_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
# Every module depends on every include (*.glsl), so a new include needs no list.
file(GLOB _includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)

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

# The frame's shaders: one module per line of variants.txt, the only list of
# them. spirv/variants.h gives C++ the enum Variant, spirv/variant_sources.h
# each line's source and defines, spirv/built_in.h the compiled words.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/variants.txt)
file(STRINGS variants.txt _variant_lines REGEX "^[a-z]")
set(_enum "")
set(_sources "")
set(_includes_of_words "")
set(_words "")
foreach(line IN LISTS _variant_lines)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(POP_FRONT fields symbol source)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    message(FATAL_ERROR "shaders/variants.txt: ${symbol}'s source ${source} is not in shaders/")
  endif()
  xilight_shader(${source} ${symbol} DEFINES ${fields})
  list(JOIN fields " " defines)
  string(APPEND _enum "    ${symbol},\n")
  string(APPEND _sources "    {\"${symbol}\", \"${source}\", \"${defines}\"},\n")
  string(APPEND _includes_of_words "#include \"spirv/${symbol}.h\"\n")
  string(APPEND _words "    {::${symbol}, std::size(::${symbol})},\n")
endforeach()
list(LENGTH _variant_lines _count)
# Three headers, so that a changed define recompiles only what reads it.
configure_file(variants.h.in ${XILIGHT_SPIRV_DIR}/spirv/variants.h @ONLY)
configure_file(variant_sources.h.in ${XILIGHT_SPIRV_DIR}/spirv/variant_sources.h @ONLY)
configure_file(built_in.h.in ${XILIGHT_SPIRV_DIR}/spirv/built_in.h @ONLY)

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
