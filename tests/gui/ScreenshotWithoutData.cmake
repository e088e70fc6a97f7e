# fgcontrol --screenshot on a saved setup whose .data is gone: exit 2 with a
# message naming the .data; with --no-data it renders the XML alone.
#   cmake -DFGCONTROL=... -DEXAMPLE=... -DWORK=... -P ScreenshotWithoutData.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(COPY "${EXAMPLE}" DESTINATION "${WORK}")  # the XML only
get_filename_component(name "${EXAMPLE}" NAME)
execute_process(COMMAND "${FGCONTROL}" --screenshot "${WORK}/shot.png" "${WORK}/${name}"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit 2 without the .data, got ${rc}: ${err}")
endif()
string(REGEX REPLACE "\\.xml$" ".data" data "${name}")
string(FIND "${err}" "${data}: file not found" at)
if(at LESS 0)
  message(FATAL_ERROR "the message does not name ${data}: ${err}")
endif()
if(EXISTS "${WORK}/shot.png")
  message(FATAL_ERROR "a screenshot was written although the setup did not open")
endif()
execute_process(COMMAND "${FGCONTROL}" --screenshot "${WORK}/shot.png" --no-data "${WORK}/${name}"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/shot.png")
  message(FATAL_ERROR "--no-data did not render the XML alone (exit ${rc}): ${err}")
endif()
