# cmake -P run_consumer.cmake: install the install component COMPONENT of
# BUILD_DIR into a scratch prefix, then configure, build and run the consumer
# project against it (RUN_CTEST: run its tests instead). Any failing step
# stops the test with that step's output.
#   RUN=a,b,c              the programs to run (default: consumer)
#   NO_VULKAN_SYMBOLS=ON   first check with NM (nm -u) that none of them has an
#                          undefined vk* symbol: they load Vulkan themselves
# A program that exits with 77 found no device: the script prints
# "xilight-consumer-skipped" (the test's SKIP_REGULAR_EXPRESSION).
foreach(var BUILD_DIR COMPONENT PROJECT_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake needs -D${var}=...")
  endif()
endforeach()
if("${CONFIG}" STREQUAL "")
  set(CONFIG Release)
endif()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})  # a stale prefix or cache must not hide a broken package

include(${CMAKE_CURRENT_LIST_DIR}/step.cmake)

# Only the component: the package must not need anything else installed.
step("installing component '${COMPONENT}' of ${BUILD_DIR} into ${prefix}"
     ${CMAKE_COMMAND} --install ${BUILD_DIR} --component ${COMPONENT} --prefix ${prefix} --config ${CONFIG})

set(make_program)
if(NOT "${MAKE_PROGRAM}" STREQUAL "")
  set(make_program -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
step("configuring the consumer project"
     ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${build} -G ${GENERATOR} ${make_program}
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${CONFIG} -DCMAKE_PREFIX_PATH=${prefix}
     "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"  # a sanitizer build's library needs the same flags to link
     ${CONSUMER_DEFINES})
step("building the consumer project" ${CMAKE_COMMAND} --build ${build} --config ${CONFIG})

if(RUN_CTEST)
  # A golden-test project: bless its golden once, then the test must pass.
  step("blessing the consumer's golden" ${CMAKE_COMMAND} -E env XILIGHT_BLESS=1
       ${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure)
  step("running the consumer's tests" ${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure)
  message("${step_output}")
  return()
endif()

if("${RUN}" STREQUAL "")
  set(RUN consumer)
endif()
string(REPLACE "," ";" programs "${RUN}")
foreach(program IN LISTS programs)
  # Single-config generators put the binary in the build folder, multi-config ones in a folder per config.
  find_program(exe_${program} NAMES ${program} PATHS ${build} ${build}/${CONFIG} NO_DEFAULT_PATH REQUIRED)
  set(exe ${exe_${program}})
  if(NO_VULKAN_SYMBOLS)
    step("listing the undefined symbols of ${program}" ${NM} -u ${exe})
    string(REGEX MATCHALL "[Uw] vk[A-Za-z0-9_@.]*" vulkan_symbols "${step_output}")
    if(vulkan_symbols)
      message(FATAL_ERROR "${program} needs Vulkan symbols at link time: ${vulkan_symbols}")
    endif()
    message(STATUS "${program}: no undefined vk* symbol (nm -u)")
  endif()
  execute_process(COMMAND ${exe} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  message("${output}")
  if(result EQUAL 77 AND "$ENV{XILIGHT_REQUIRE_DEVICE}" AND NOT "$ENV{XILIGHT_REQUIRE_DEVICE}" STREQUAL "0")
    message(FATAL_ERROR "${program} found no Vulkan device to run on, and XILIGHT_REQUIRE_DEVICE is set")
  elseif(result EQUAL 77)
    message("xilight-consumer-skipped: ${program} found no Vulkan device to run on")
  elseif(NOT result EQUAL 0)
    message(FATAL_ERROR "running ${program} failed (${result})")
  else()
    message(STATUS "running ${program}: ok")
  endif()
endforeach()
