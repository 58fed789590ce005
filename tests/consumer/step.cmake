# step(DESCRIPTION COMMAND...): runs the command; a failure stops the script
# with the description and the command's output, else it says "ok" and leaves
# the output in step_output. Included by the consumer and graph-alone scripts.
function(step description)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${description} failed (${result}):\n${output}")
  endif()
  message(STATUS "${description}: ok")
  set(step_output "${output}" PARENT_SCOPE)
endfunction()
