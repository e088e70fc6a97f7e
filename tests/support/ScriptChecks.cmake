# What the CMake test scripts (cmake -P) share: checks on a program's output.
#   expect(TEXT WHAT)          fails unless WHAT occurs in TEXT
#   expect_not(TEXT WHAT)      fails if it does
#   run_status(OUT ERR STATUS COMMAND...)  runs COMMAND, keeps stdout, stderr and the exit status
function(expect text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected\n  ${what}\nin\n${text}")
  endif()
endfunction()
function(expect_not text what)
  string(FIND "${text}" "${what}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "did not expect\n  ${what}\nin\n${text}")
  endif()
endfunction()
function(run_status out err status)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE o ERROR_VARIABLE e RESULT_VARIABLE r)
  set(${out} "${o}" PARENT_SCOPE)
  set(${err} "${e}" PARENT_SCOPE)
  set(${status} "${r}" PARENT_SCOPE)
endfunction()
