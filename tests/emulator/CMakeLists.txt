# The pendulum emulator itself (src/emulator): its argument parser
# in-process, and the program on a pseudo-terminal, read raw.
add_executable(test_emulator PendulumEmulatorTest.cpp)
target_link_libraries(test_emulator PRIVATE fgc_emulator fgc_pendulum fgc_test_support Qt5::Core GTest::gtest_main)
add_dependencies(test_emulator fgcontrol-pendulum-emulator)
target_compile_definitions(test_emulator PRIVATE
  FGC_PENDULUM_EMULATOR="$<TARGET_FILE:fgcontrol-pendulum-emulator>")
gtest_discover_tests(test_emulator)
