#include "emulator/PendulumEmulator.h"

#include "emulator/EmulatorSupport.h"

#include "datasources/pendulum/PendulumFrameDecoder.h"
#include "datasources/pendulum/PendulumProtocol.h"
#include "datasources/pendulum/PotentiometerAngleDecoder.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"

#include <unistd.h>

#include <iostream>
#include <random>
#include <vector>

using namespace EmulatorSupport;

std::string PendulumEmulator::usage() {
    return "usage: fgcontrol-pendulum-emulator [options]\n"
           "Opens a pseudo-terminal that speaks the FGControl pendulum protocol (docs/serial-protocol.md),\n"
           "driven by a simulated pendulum in real time, and prints the slave device path on stdout.\n"
           "  --link PATH              also create the symlink PATH to the slave device\n"
           "  --garbage-every N        insert 1..8 random bytes after every Nth frame\n"
           "  --garbage-after-ms T     from T ms after the start on, send only random bytes (7 a\n"
           "                           millisecond, a frame's worth) instead of frames: a garbled line\n"
           "  --stall-after-ms T       stop sending frames T ms after the start ...\n"
           "  --stall-ms D             ... for D ms (the pendulum keeps moving)\n"
           "  --exit-after-ms T        end after T ms: the device disappears\n"
           "  --initial-angle DEG      start the blade at DEG degrees (0 = hanging down)\n"
           "  --seed S                 seed of the garbage bytes\n"
           "  --help                   this text\n"
           "SIGTERM and SIGINT end it cleanly (the symlink is removed).\n";
}

bool PendulumEmulator::parseArguments(int argc, char** argv, Options& options, std::string& message,
                                      bool& helpRequested) {
    return parseOptions(argc, argv,
                        {{"--link", textOption(options.linkPath)},
                         {"--garbage-every", numberOption(options.garbageEvery)},
                         {"--garbage-after-ms", numberOption(options.garbageOnlyAfterMilliseconds)},
                         {"--stall-after-ms", numberOption(options.stallAfterMilliseconds)},
                         {"--stall-ms", numberOption(options.stallMilliseconds)},
                         {"--exit-after-ms", numberOption(options.exitAfterMilliseconds)},
                         {"--initial-angle", numberOption(options.initialAngleDegrees)},
                         {"--seed", numberOption(options.seed)}},
                        usage(), message, helpRequested);
}

PendulumEmulator::PendulumEmulator(const Options& options) : options_(options) {}

int PendulumEmulator::run() {
    installTerminationHandlers();
    PseudoTerminal terminal;
    std::string problem;
    if (!terminal.open(options_.linkPath, problem)) {
        std::cerr << "fgcontrol-pendulum-emulator: " << problem << "\n";
        return 1;
    }
    const int master = terminal.master();
    std::cout << terminal.slavePath() << std::endl;

    int status = 0;
    try {
        SimulatedPendulum pendulum;
        pendulum.setState(options_.initialAngleDegrees, 0);
        const PotentiometerAngleDecoder potentiometers;
        PendulumFrameDecoder commands(PendulumProtocol::FrameKind::MotorCommand);
        std::mt19937_64 garbageRandom(options_.seed);
        std::vector<std::uint8_t> outgoing;
        std::uint8_t sequence = 0;
        constexpr long frameNanoseconds = 1000000000L / PendulumProtocol::framesPerSecond;

        const timespec start = now();
        timespec due = start;
        long frame = 0;
        while (!terminationRequested()) {
            due = addNanoseconds(due, frameNanoseconds);
            if (!sleepUntil(due)) break;
            const timespec current = now();
            // Far behind (the machine was busy): skip ahead rather than
            // replaying the backlog at full speed.
            if (millisecondsBetween(due, current) > 200) due = current;
            const long elapsed = millisecondsBetween(start, current);
            if (options_.exitAfterMilliseconds >= 0 && elapsed >= options_.exitAfterMilliseconds) break;

            std::uint8_t incoming[256];
            ssize_t got;
            while ((got = ::read(master, incoming, sizeof incoming)) > 0) {
                commands.feed(incoming, static_cast<std::size_t>(got));
                double command = 0;
                while (commands.nextMotorCommand(command)) pendulum.setMotorCommand(command);
            }

            pendulum.advance(1.0 / PendulumProtocol::framesPerSecond);
            ++frame;

            const bool stalled = options_.stallAfterMilliseconds >= 0 && elapsed >= options_.stallAfterMilliseconds &&
                                 elapsed < options_.stallAfterMilliseconds + options_.stallMilliseconds;
            if (stalled) continue;
            const bool garbled =
                options_.garbageOnlyAfterMilliseconds >= 0 && elapsed >= options_.garbageOnlyAfterMilliseconds;
            if (garbled) {
                // A frame's worth of random bytes instead of the frame (a false
                // frame among them is rare: about 6 in 10^8 per byte,
                // docs/serial-protocol.md).
                for (std::size_t i = 0; i < PendulumProtocol::sensorFrameSize; ++i)
                    outgoing.push_back(static_cast<std::uint8_t>(garbageRandom()));
            } else {
                const auto readings = potentiometers.readingsFor(pendulum.angleDegrees());
                PendulumProtocol::SensorReading reading;
                reading.sequence = sequence++;
                reading.potentiometerA = static_cast<std::uint16_t>(readings[0]);
                reading.potentiometerB = static_cast<std::uint16_t>(readings[1]);
                const auto bytes = PendulumProtocol::encodeSensorFrame(reading);
                outgoing.insert(outgoing.end(), bytes.begin(), bytes.end());
                if (options_.garbageEvery > 0 && frame % options_.garbageEvery == 0) {
                    const int count = 1 + static_cast<int>(garbageRandom() % 8);
                    for (int i = 0; i < count; ++i) outgoing.push_back(static_cast<std::uint8_t>(garbageRandom()));
                }
            }
            const ssize_t written = ::write(master, outgoing.data(), outgoing.size());
            // A client that does not read (or none at all) fills the line's
            // buffer; like a microcontroller, drop what does not fit.
            (void)written;
            outgoing.clear();
        }
    } catch (const FWError& e) {
        std::cerr << "fgcontrol-pendulum-emulator: " << e.what() << "\n";
        status = 1;
    }
    return status;
}
