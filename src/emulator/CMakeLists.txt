# The device emulators: pseudo-terminals speaking a device's serial protocol,
# driven by its simulation in real time (docs/serial-protocol.md).
#  fgcontrol-pendulum-emulator  the pendulum's microcontroller (SimulatedPendulum)
#  fgcontrol-katana-emulator    the Katana 300's controller box (SimulatedKatana)
# Each emulator is a library, so that tests/emulator can call its argument
# parser in-process; the main files only wire them to the command line.
# fgc_emulator_support holds what both share (the pseudo-terminal, signals,
# the clock, the command line).
add_library(fgc_emulator_support STATIC EmulatorSupport.cpp)
target_include_directories(fgc_emulator_support PUBLIC ${PROJECT_SOURCE_DIR}/src)

add_library(fgc_emulator STATIC PendulumEmulator.cpp)
target_include_directories(fgc_emulator PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_emulator PUBLIC fgc_pendulum PRIVATE fgc_emulator_support fgc_error)

add_executable(fgcontrol-pendulum-emulator main.cpp)
target_link_libraries(fgcontrol-pendulum-emulator PRIVATE fgc_emulator fgc_emulator_support)

add_library(fgc_katana_emulator STATIC KatanaEmulator.cpp)
target_include_directories(fgc_katana_emulator PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_katana_emulator PUBLIC fgc_katana PRIVATE fgc_emulator_support fgc_error)

add_executable(fgcontrol-katana-emulator katana_main.cpp)
target_link_libraries(fgcontrol-katana-emulator PRIVATE fgc_katana_emulator fgc_emulator_support)
