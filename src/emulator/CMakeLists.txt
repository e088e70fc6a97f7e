# fgcontrol-pendulum-emulator: a pseudo-terminal speaking the pendulum
# protocol, driven by SimulatedPendulum in real time (docs/serial-protocol.md).
add_executable(fgcontrol-pendulum-emulator
  main.cpp
  PendulumEmulator.cpp
)
target_include_directories(fgcontrol-pendulum-emulator PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgcontrol-pendulum-emulator PRIVATE fgc_pendulum fgc_error)
