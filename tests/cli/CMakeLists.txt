# fgcontrol-cli commands run in-process, and the regression against libDAI's
# reference results (tests/data/*/reference).
add_executable(test_cli
  CliTest.cpp
  CliSerialRunTest.cpp
  HnnCliTest.cpp
  LibdaiRegressionTest.cpp
  ReliabilityTest.cpp
)
# The tests read and write .fg / .uai themselves (fgc_io).
target_link_libraries(test_cli PRIVATE fgc_cli fgc_io fgc_error fgc_test_support Qt5::Core GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE FGC_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
  FGC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FGC_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FGC_PENDULUM_EMULATOR="$<TARGET_FILE:fgcontrol-pendulum-emulator>")
# `run` against a stalling device (CliSerialRunTest) starts the emulator.
add_dependencies(test_cli fgcontrol-pendulum-emulator)
# The whole suite takes a few seconds (the serial run about 5 s, a disk-full
# run about 1 s); nothing needs the `slow` label.
gtest_discover_tests(test_cli)
