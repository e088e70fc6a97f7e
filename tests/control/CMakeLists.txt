add_executable(test_control ControlTest.cpp ControlLoopTest.cpp EveryTypeRoundTripTest.cpp)
# control is the top headless layer: with the example module, every model
# library (and so every registered class) is linked here.
target_link_libraries(test_control PRIVATE fgc_builtin_modules fgc_examplemodule fgc_error fgc_test_support GTest::gtest_main)
# The serial tests run the pendulum emulator from its build location.
add_dependencies(test_control fgcontrol-pendulum-emulator)
target_compile_definitions(test_control PRIVATE
  FGC_PENDULUM_EMULATOR="$<TARGET_FILE:fgcontrol-pendulum-emulator>"
  FGC_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(test_control)

# The experiments (a)-(e) end to end with the full 500 targets, each checked
# against its bound (docs/results-pendulum.md). Label "slow": not in the
# default run (scripts/test.sh runs ctest -LE slow); run them with
#   ctest --test-dir build -L slow
# The bounds come from the dissertation's figures on the real pendulum
# ((a)-(d) §3.2.8, (e) §3.6.1: 49°, 11.2°, 15.9°, 9.5°, 12.5°), not from
# our own runs: (d) and (e) must reach the dissertation's figure; (b) and (c)
# may be at most 25 % worse (a simulator, not the real pendulum, and other
# exploration data); (a), the controller that fails, must fail at least as
# clearly (no better than 75 % of 49°).
if(TARGET fgcontrol-cli)
  foreach(spec "a;36.75;1000" "b;0;14.0" "c;0;19.9" "d;0;9.5" "e;0;12.5")
    list(GET spec 0 x)
    list(GET spec 1 lo)
    list(GET spec 2 hi)
    add_test(NAME experiment_pendulum-${x}
             COMMAND ${CMAKE_COMMAND}
                     -DCLI=$<TARGET_FILE:fgcontrol-cli>
                     -DSETUP=${PROJECT_SOURCE_DIR}/examples/pendulum-${x}.xml
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/experiment-${x}
                     -DMINIMUM=${lo} -DMAXIMUM=${hi}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckExperiment.cmake)
    set_tests_properties(experiment_pendulum-${x} PROPERTIES LABELS slow TIMEOUT 600)
  endforeach()
endif()

# (f) and (g) end to end, checked against what §3.6.2 and §3.2.5 state
# (tests/control/check_pendulum_experiment.py), label "slow": (f) trains four
# models for 300 EM rounds (about 10 minutes), (g) takes seconds.
if(TARGET fgcontrol-cli)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    foreach(x f g)
      add_test(NAME experiment_pendulum-${x}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_pendulum_experiment.py ${x}
                       $<TARGET_FILE:fgcontrol-cli> ${PROJECT_SOURCE_DIR}/examples/pendulum-${x}.xml
                       ${CMAKE_CURRENT_BINARY_DIR}/experiment-${x})
      set_tests_properties(experiment_pendulum-${x} PROPERTIES LABELS slow TIMEOUT 1800)
    endforeach()
  endif()
  # In the default run: the setup of (a)-(e) on Fig. 2.4's simulator loads.
  add_test(NAME example_pendulum-energy-coding_loads
           COMMAND $<TARGET_FILE:fgcontrol-cli> info ${PROJECT_SOURCE_DIR}/examples/pendulum-energy-coding.xml)
endif()

# The serial example end to end against the pendulum emulator on a
# pseudo-terminal (real time: about 70 s), label "slow" as above.
if(TARGET fgcontrol-cli AND TARGET fgcontrol-pendulum-emulator)
  add_test(NAME experiment_pendulum-serial
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/RunSerialExample.sh
                   $<TARGET_FILE:fgcontrol-pendulum-emulator> $<TARGET_FILE:fgcontrol-cli>
                   ${PROJECT_SOURCE_DIR}/examples/pendulum-serial.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/experiment-serial pendulum)
  set_tests_properties(experiment_pendulum-serial PROPERTIES LABELS slow TIMEOUT 300)
  # In the default run: the example at least loads (with its .data).
  add_test(NAME example_pendulum-serial_loads
           COMMAND $<TARGET_FILE:fgcontrol-cli> info ${PROJECT_SOURCE_DIR}/examples/pendulum-serial.xml)
endif()

# The Katana experiment of §3.7 end to end (20,000 points, 3000 EM rounds,
# 200 targets for the controller and the KDL baseline: about 9 minutes),
# and with 200,000 points (about 21 minutes; there the goal of at least 90 %
# of the targets within one bin is checked), label "slow"; bounds in
# check_katana_experiment.py.
if(TARGET fgcontrol-cli)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME experiment_katana-ik
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_katana_experiment.py
                     $<TARGET_FILE:fgcontrol-cli> ${PROJECT_SOURCE_DIR}/examples/katana-ik.xml
                     ${CMAKE_CURRENT_BINARY_DIR}/experiment-katana-ik)
    set_tests_properties(experiment_katana-ik PROPERTIES LABELS slow TIMEOUT 1800)
    add_test(NAME experiment_katana-ik-200k
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_katana_experiment.py
                     $<TARGET_FILE:fgcontrol-cli> ${PROJECT_SOURCE_DIR}/examples/katana-ik-200k.xml
                     ${CMAKE_CURRENT_BINARY_DIR}/experiment-katana-ik-200k 0.9)
    set_tests_properties(experiment_katana-ik-200k PROPERTIES LABELS slow TIMEOUT 3600)
  endif()
  # In the default run: the Katana examples load (with their .data).
  foreach(example katana-ik katana-ik-200k katana-sweep katana-serial)
    add_test(NAME example_${example}_loads
             COMMAND $<TARGET_FILE:fgcontrol-cli> info ${PROJECT_SOURCE_DIR}/examples/${example}.xml)
  endforeach()
endif()

# The arm over a serial line against the Katana emulator (real time: 500
# recorded points and 2 x 2 targets of 10 s, about 2 minutes), label "slow".
if(TARGET fgcontrol-cli AND TARGET fgcontrol-katana-emulator)
  add_test(NAME experiment_katana-serial
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/RunSerialExample.sh
                   $<TARGET_FILE:fgcontrol-katana-emulator> $<TARGET_FILE:fgcontrol-cli>
                   ${PROJECT_SOURCE_DIR}/examples/katana-serial.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/experiment-katana-serial arm)
  set_tests_properties(experiment_katana-serial PROPERTIES LABELS slow TIMEOUT 600)
endif()
