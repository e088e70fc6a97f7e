# fgcontrol-cli commands run in-process, and the regression against libDAI's
# reference results (tests/data/*/reference).
add_executable(test_cli
  CliTest.cpp
  CliSerialRunTest.cpp
  HnnCliTest.cpp
  KatanaCliTest.cpp
  LibdaiRegressionTest.cpp
  ReliabilityTest.cpp
  TrainExploreCliTest.cpp
  TraceCsvCliTest.cpp
)
# The tests read and write .fg / .uai themselves (fgc_io).
target_link_libraries(test_cli PRIVATE fgc_cli fgc_builtin_modules fgc_examplemodule fgc_io fgc_error fgc_test_support Qt5::Core GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE FGC_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
  FGC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FGC_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FGC_PENDULUM_EMULATOR="$<TARGET_FILE:fgcontrol-pendulum-emulator>"
  FGC_KATANA_EMULATOR="$<TARGET_FILE:fgcontrol-katana-emulator>"
  FGC_CLI="$<TARGET_FILE:fgcontrol-cli>")
# `run` against a stalling device (CliSerialRunTest) starts the emulator.
add_dependencies(test_cli fgcontrol-pendulum-emulator fgcontrol-katana-emulator)
# Ctrl-C is also sent to a real fgcontrol-cli process (TrainExploreCliTest).
add_dependencies(test_cli fgcontrol-cli)
# The whole suite takes a few seconds (the serial run about 5 s, a disk-full
# run about 1 s); nothing needs the `slow` label.
gtest_discover_tests(test_cli)

# fgcontrol-cli under mpirun (a build with MPI and an mpirun to start it):
# 2 ranks give one run's result; a failing rank ends every rank with status
# 2 and one line, without a hang. OpenMPI refuses to run as root (CI) unless
# told it may.
if(MPI_FOUND AND TARGET fgcontrol-cli AND CMAKE_VERSION VERSION_GREATER_EQUAL 3.19)
  find_program(FGC_MPIRUN NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  if(FGC_MPIRUN)
    foreach(mode merge failure)
      add_test(NAME cli_mpi_${mode}
               COMMAND ${CMAKE_COMMAND} -DMPIRUN=${FGC_MPIRUN} -DCLI=$<TARGET_FILE:fgcontrol-cli>
                       -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi-${mode}
                       -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckMpiRun.cmake)
      set_tests_properties(cli_mpi_${mode} PROPERTIES TIMEOUT 120
                           ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    endforeach()
  endif()
endif()
