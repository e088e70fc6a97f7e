add_executable(test_framework
  TestObjects.cpp
  FWSerializableTest.cpp
  FWSetupFileTest.cpp
  FWPropertiesModelTest.cpp
)
target_link_libraries(test_framework PRIVATE fgc_framework Qt5::Test GTest::gtest_main)
gtest_discover_tests(test_framework)
