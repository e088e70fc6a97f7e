// fgcontrol-pendulum-emulator: the pendulum's microcontroller on a
// pseudo-terminal, for running the serial path without hardware.
#include "emulator/PendulumEmulator.h"

#include <iostream>

int main(int argc, char** argv) {
    PendulumEmulator::Options options;
    std::string message;
    bool help = false;
    if (!PendulumEmulator::parseArguments(argc, argv, options, message, help)) {
        (help ? std::cout : std::cerr) << message;
        return help ? 0 : 2;
    }
    return PendulumEmulator(options).run();
}
