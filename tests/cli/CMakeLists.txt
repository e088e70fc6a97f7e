# fgcontrol-cli commands run in-process, and the regression against libDAI's
# reference results (tests/data/*/reference).
add_executable(test_cli
  CliTest.cpp
  LibdaiRegressionTest.cpp
  ReliabilityTest.cpp
)
target_link_libraries(test_cli PRIVATE fgc_cli Qt5::Core GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE FGC_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data" FGC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The whole suite takes a few seconds; nothing needs the `slow` label.
gtest_discover_tests(test_cli)
