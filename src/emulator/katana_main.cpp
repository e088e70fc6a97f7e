// fgcontrol-katana-emulator: the Katana 300's controller box on a
// pseudo-terminal, for running SerialKatana without the arm.
#include "emulator/EmulatorSupport.h"
#include "emulator/KatanaEmulator.h"

int main(int argc, char** argv) { return EmulatorSupport::emulatorMain<KatanaEmulator>(argc, argv); }
