# Golden-image tests for CTest, for xilight's own tests and for other
# projects (installed with the `tools` component of the xilight package).
#
#   xilight_add_golden_test(NAME name SCENE scene.gltf GOLDEN golden.png
#                           [ARGS render options...] [TOLERANCE diff options...]
#                           [DRIVER_FILE file] [XILIGHT executable])
#
# registers the CTest test `golden.<name>` (label `golden`). It renders SCENE
# offscreen with `xilight render ... ARGS`, compares the result with GOLDEN
# using `xilight diff TOLERANCE`, and
#  - skips (does not fail) when no Vulkan device exists, or when DRIVER_FILE
#    names another driver than the one rendering (one clear message instead
#    of a wall of failures);
#  - on failure leaves actual.png, golden.png, difference.png, heatmap.png
#    and diff.json in <build>/golden/<name>/, adds the test to the
#    self-contained report <build>/golden/report.html, and prints the command
#    that re-blesses it;
#  - with XILIGHT_BLESS=1 in the environment, replaces GOLDEN by the new
#    render (and DRIVER_FILE by the current driver) instead of comparing.
#
# TOLERANCE defaults to XILIGHT_GOLDEN_TOLERANCE, the policy of docs/ci.md:
# a pixel fails when a channel is 2 or more 8-bit values off, up to 0.2% of
# the pixels may fail, and the PSNR must stay above 60 dB. It lets through
# the rounding that lavapipe's code for another CPU differs by, and catches a
# shadow moved by one texel, a texture flipped and a colour 2/255 off over 1%
# of the image (the test golden_tolerance). `TOLERANCE EXACT` compares
# exactly.
#
# lavapipe compiles shaders for the CPU it runs on. The goldens are rendered
# with GALLIUM_OVERRIDE_CPU_CAPS=XILIGHT_GOLDEN_CPU_CAPS: on x86-64, the code
# of a CPU with SSE4.1 and without AVX, FMA or AVX-512, which every x86-64
# CPU since 2008 runs, so the same code runs on all of them. Other drivers
# and CPUs ignore it; a GALLIUM_OVERRIDE_CPU_CAPS already in the environment
# (empty: the CPU's own code) is kept.
set(XILIGHT_GOLDEN_TOLERANCE --fail 0.0059 --failpercent 0.2 --psnr-min 60)
set(XILIGHT_GOLDEN_CPU_CAPS sse4.1)
set(_XILIGHT_GOLDEN_DRIVER "${CMAKE_CURRENT_LIST_DIR}/xilight-golden-test.sh")

function(xilight_add_golden_test)
  cmake_parse_arguments(G "" "NAME;SCENE;GOLDEN;DRIVER_FILE;XILIGHT" "ARGS;TOLERANCE" ${ARGN})
  foreach(required NAME SCENE GOLDEN)
    if(NOT G_${required})
      message(FATAL_ERROR "xilight_add_golden_test: ${required} is required")
    endif()
  endforeach()
  if(NOT G_XILIGHT)
    if(TARGET xilight::xilight)
      set(G_XILIGHT $<TARGET_FILE:xilight::xilight>)
    elseif(TARGET xilight)
      set(G_XILIGHT $<TARGET_FILE:xilight>)
    else()
      message(FATAL_ERROR "xilight_add_golden_test: no xilight executable; find_package(xilight COMPONENTS tools) first")
    endif()
  endif()
  if(NOT DEFINED G_TOLERANCE)
    set(G_TOLERANCE ${XILIGHT_GOLDEN_TOLERANCE})
  elseif(G_TOLERANCE STREQUAL "EXACT")
    set(G_TOLERANCE "")
  endif()
  string(JOIN " " tolerance ${G_TOLERANCE})
  add_test(NAME golden.${G_NAME}
           COMMAND bash ${_XILIGHT_GOLDEN_DRIVER} ${G_NAME} ${G_XILIGHT} ${G_SCENE} ${G_GOLDEN}
                   ${CMAKE_BINARY_DIR}/golden "${G_DRIVER_FILE}" "${tolerance}" ${XILIGHT_GOLDEN_CPU_CAPS} -- ${G_ARGS})
  set_tests_properties(golden.${G_NAME} PROPERTIES LABELS golden SKIP_RETURN_CODE 77)
endfunction()

# xilight_add_golden_driver_check(DRIVER_FILE file [XILIGHT executable]):
# the test `golden_driver`, which fails once, with an explanation, when the
# device's driver is not the one the goldens were recorded with.
function(xilight_add_golden_driver_check)
  cmake_parse_arguments(G "" "DRIVER_FILE;XILIGHT" "" ${ARGN})
  if(NOT G_XILIGHT)
    if(TARGET xilight::xilight)
      set(G_XILIGHT $<TARGET_FILE:xilight::xilight>)
    else()
      set(G_XILIGHT $<TARGET_FILE:xilight>)
    endif()
  endif()
  add_test(NAME golden_driver COMMAND bash ${_XILIGHT_GOLDEN_DRIVER} --driver-check ${G_XILIGHT} ${G_DRIVER_FILE})
  set_tests_properties(golden_driver PROPERTIES LABELS golden SKIP_RETURN_CODE 77)
endfunction()
