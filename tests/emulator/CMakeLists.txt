# The device emulators themselves (src/emulator): their argument parsers
# in-process, and the programs on a pseudo-terminal, read raw.
add_executable(test_emulator PendulumEmulatorTest.cpp KatanaEmulatorTest.cpp)
target_link_libraries(test_emulator PRIVATE fgc_emulator fgc_katana_emulator fgc_pendulum fgc_katana
  fgc_test_support Qt5::Core GTest::gtest_main)
add_dependencies(test_emulator fgcontrol-pendulum-emulator fgcontrol-katana-emulator)
target_compile_definitions(test_emulator PRIVATE
  FGC_PENDULUM_EMULATOR="$<TARGET_FILE:fgcontrol-pendulum-emulator>"
  FGC_KATANA_EMULATOR="$<TARGET_FILE:fgcontrol-katana-emulator>")
gtest_discover_tests(test_emulator)
