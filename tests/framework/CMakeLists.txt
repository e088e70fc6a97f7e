add_executable(test_framework
  TestObjects.cpp
  FWSerializableTest.cpp
  FWSetupFileTest.cpp
  FWPropertiesModelTest.cpp
  FWChangeTest.cpp
  SafeSaveTest.cpp
)
target_link_libraries(test_framework PRIVATE
  fgc_framework fgc_storage fgc_error fgc_test_support Qt5::Test GTest::gtest_main)
gtest_discover_tests(test_framework)
