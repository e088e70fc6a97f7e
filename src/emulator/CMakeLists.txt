# fgcontrol-pendulum-emulator: a pseudo-terminal speaking the pendulum
# protocol, driven by SimulatedPendulum in real time (docs/serial-protocol.md).
# The emulator itself is a library, so that tests/emulator can call its
# argument parser in-process; main.cpp only wires it to the command line.
add_library(fgc_emulator STATIC PendulumEmulator.cpp)
target_include_directories(fgc_emulator PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_emulator PUBLIC fgc_pendulum PRIVATE fgc_error)

add_executable(fgcontrol-pendulum-emulator main.cpp)
target_link_libraries(fgcontrol-pendulum-emulator PRIVATE fgc_emulator)
