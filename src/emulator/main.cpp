// fgcontrol-pendulum-emulator: the pendulum's microcontroller on a
// pseudo-terminal, for running the serial path without hardware.
#include "emulator/EmulatorSupport.h"
#include "emulator/PendulumEmulator.h"

int main(int argc, char** argv) { return EmulatorSupport::emulatorMain<PendulumEmulator>(argc, argv); }
