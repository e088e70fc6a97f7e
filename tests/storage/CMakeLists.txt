add_executable(test_storage AtomicFileTest.cpp)
target_link_libraries(test_storage PRIVATE fgc_storage fgc_error GTest::gtest_main)
gtest_discover_tests(test_storage)
