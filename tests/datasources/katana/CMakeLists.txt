add_executable(test_katana
  KatanaKinematicsTest.cpp
  KatanaProtocolTest.cpp
  SimulatedKatanaTest.cpp
)
target_link_libraries(test_katana PRIVATE fgc_katana fgc_error fgc_test_support Qt5::Core GTest::gtest_main)
gtest_discover_tests(test_katana)
