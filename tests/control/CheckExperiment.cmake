# Runs one example experiment with fgcontrol-cli on a copy of its setup (so
# that the checked-in .data stays untrained) and checks that the average
# angle deviation lies in [MINIMUM, MAXIMUM].
#   cmake -DCLI=... -DSETUP=examples/pendulum-X.xml -DWORK=dir -DMINIMUM=lo -DMAXIMUM=hi -P CheckExperiment.cmake
get_filename_component(name ${SETUP} NAME_WE)
get_filename_component(dir ${SETUP} DIRECTORY)
file(MAKE_DIRECTORY ${WORK})
file(COPY ${dir}/${name}.xml ${dir}/${name}.data DESTINATION ${WORK})
execute_process(COMMAND ${CLI} run ${WORK}/${name}.xml --targets 500 --quiet --results ${WORK}/results.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fgcontrol-cli run failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "average_angle_deviation_deg\t([-+0-9.eE]+)")
  message(FATAL_ERROR "no average angle deviation in the output:\n${out}")
endif()
set(deviation ${CMAKE_MATCH_1})
message(STATUS "${name}: average angle deviation ${deviation} deg (bounds ${MINIMUM} .. ${MAXIMUM})")
if(deviation LESS MINIMUM OR deviation GREATER MAXIMUM)
  message(FATAL_ERROR "${name}: average angle deviation ${deviation} deg is outside ${MINIMUM} .. ${MAXIMUM}")
endif()
