#pragma once

#include <cstdint>
#include <string>

// Plays the pendulum's microcontroller on a pseudo-terminal: a program
// opening the slave side sees what a real pendulum sends over USB serial
// (docs/serial-protocol.md). A SimulatedPendulum runs in real time in 1 ms
// slices; after each slice one sensor frame with the two potentiometer
// readings goes out, and received motor command frames are applied at once
// (the real latency then comes from the serial path, as on the hardware).
//
// Faults for tests: random garbage between frames, a garbled line (from
// some time on nothing but random bytes, like a device at the wrong baud
// rate), a stall (no frames for a while, the pendulum keeps moving), and the
// device disappearing (the program ends and the pseudo-terminal hangs up).
class PendulumEmulator {
public:
    struct Options {
        std::string linkPath;          // a symlink to the slave, if not empty
        long garbageEvery = 0;         // insert 1..8 random bytes after every Nth frame (0 = never)
        long garbageOnlyAfterMilliseconds = -1;  // from then on only random bytes, no frames (-1 = never)
        long stallAfterMilliseconds = -1;  // start of the stall (-1 = none)
        long stallMilliseconds = 0;
        long exitAfterMilliseconds = -1;   // -1 = run until SIGTERM / SIGINT
        double initialAngleDegrees = 0;
        std::uint64_t seed = 1;        // for the garbage bytes
    };

    // Parses the command line; on error or --help returns false with the
    // message (or usage) in `message`.
    static bool parseArguments(int argc, char** argv, Options& options, std::string& message, bool& helpRequested);
    static std::string usage();

    explicit PendulumEmulator(const Options& options);
    // Runs until the exit time or a termination signal; returns the exit
    // status (0 = normal end).
    int run();

private:
    Options options_;
};
