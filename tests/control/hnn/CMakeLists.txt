# The HNN of Chapter 4: its compiled network and learning rules, training
# runs, path penalties and batches of worlds.
add_executable(test_hnn HnnNetworkTest.cpp HnnRunTest.cpp HnnTrainerTest.cpp PathPenaltyTest.cpp)
target_link_libraries(test_hnn PRIVATE fgc_builtin_modules fgc_error fgc_test_support GTest::gtest_main)
gtest_discover_tests(test_hnn)
