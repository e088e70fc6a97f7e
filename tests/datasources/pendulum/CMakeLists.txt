add_executable(test_pendulum
  TestMain.cpp
  PendulumProtocolTest.cpp
  SimulatedPendulumTest.cpp
  EnergyCodingSimulatedPendulumTest.cpp
  SerialPendulumEndToEndTest.cpp
  DeadDeviceTest.cpp
  PendulumRoundTripTest.cpp
)
target_link_libraries(test_pendulum PRIVATE fgc_pendulum fgc_error fgc_test_support Qt5::Core GTest::gtest)
# The end-to-end tests start the emulator from its build location.
add_dependencies(test_pendulum fgcontrol-pendulum-emulator)
target_compile_definitions(test_pendulum PRIVATE
  FGC_PENDULUM_EMULATOR="$<TARGET_FILE:fgcontrol-pendulum-emulator>")
gtest_discover_tests(test_pendulum DISCOVERY_TIMEOUT 30)
