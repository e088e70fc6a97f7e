add_executable(test_worlds
  RandomGraphTest.cpp
  MazeTest.cpp
  WorldObjectTest.cpp
)
target_link_libraries(test_worlds PRIVATE fgc_worlds fgc_error fgc_test_support Qt5::Core GTest::gtest_main)
gtest_discover_tests(test_worlds)
