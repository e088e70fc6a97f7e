# The Katana arm of §3.7: the kinematics graph, the iterative controller,
# the KDL baseline, the evaluation and the experiment object.
add_executable(test_katana_control KatanaControlTest.cpp)
target_link_libraries(test_katana_control PRIVATE fgc_builtin_modules fgc_error fgc_test_support GTest::gtest_main)
gtest_discover_tests(test_katana_control)
