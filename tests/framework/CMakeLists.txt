add_executable(test_framework
  TestObjects.cpp
  FWSerializableTest.cpp
)
target_link_libraries(test_framework PRIVATE fgc_framework GTest::gtest_main)
gtest_discover_tests(test_framework)
