add_executable(test_io
  FgFormatTest.cpp
  UaiFormatTest.cpp
  EvidenceTest.cpp
  FgWriteKillTest.cpp
)
target_link_libraries(test_io PRIVATE fgc_io fgc_error GTest::gtest_main)
# The model files the tests read live in the repository (tests/data).
target_compile_definitions(test_io PRIVATE FGC_IO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../../data")
gtest_discover_tests(test_io)
