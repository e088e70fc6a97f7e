add_executable(test_katana
  KatanaKinematicsTest.cpp
  KatanaProtocolTest.cpp
  SimulatedKatanaTest.cpp
)
target_link_libraries(test_katana PRIVATE fgc_katana fgc_error fgc_test_support Qt5::Core GTest::gtest_main)
gtest_discover_tests(test_katana)

# SerialKatana end to end against fgcontrol-katana-emulator on a
# pseudo-terminal, started from its build location.
add_executable(test_katana_serial SerialKatanaEndToEndTest.cpp)
target_link_libraries(test_katana_serial PRIVATE fgc_katana fgc_error fgc_test_support Qt5::Core GTest::gtest_main)
add_dependencies(test_katana_serial fgcontrol-katana-emulator)
target_compile_definitions(test_katana_serial PRIVATE
  FGC_KATANA_EMULATOR="$<TARGET_FILE:fgcontrol-katana-emulator>")
gtest_discover_tests(test_katana_serial)
