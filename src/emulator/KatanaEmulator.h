#pragma once

#include <cstdint>
#include <string>

// Plays the Katana 300's controller box on a pseudo-terminal: a program
// opening the slave side sees what a real arm answers on its serial line
// (KatanaProtocol; docs/serial-protocol.md, "Katana"). A SimulatedKatana
// runs in real time: at each request it advances by the time elapsed since
// the last one, so that a move takes as long as on the arm however often
// the client asks. Each reply leaves after replyDelayMilliseconds (a real
// call takes about 40 ms). B gets the version, N the encoders of all six
// motors (5 and 6 report the last target they were given), C sets one
// motor's target: A1–A4 (slave ids 1–4) start a linear move from where the
// arm is. The emulated arm has no collision filter of its own: it is
// SerialKatana's job, as it is with the real arm.
//
// Faults for tests. Counted over the replies to N and C from the
// faultsFromRequest-th such request on (the handshake stays clean, so a
// client can always connect first): every Nth reply preceded by random
// bytes, with a corrupted CRC, short of its last byte, or an error reply
// instead. Timed: a garbled line (from some time on random bytes of the
// reply's length instead of every reply, the handshake's too), a stall (no
// reply to what arrives in a window), and the device disappearing (the
// program ends and the pseudo-terminal hangs up).
class KatanaEmulator {
public:
    struct Options {
        std::string linkPath;              // a symlink to the slave, if not empty
        long replyDelayMilliseconds = 40;  // the time one call takes
        long garbageEvery = 0;             // random bytes before every Nth N/C reply (0 = never)
        long badChecksumEvery = 0;         // a corrupted CRC in every Nth N/C reply
        long shortReplyEvery = 0;          // every Nth N/C reply without its last byte
        long errorReplyEvery = 0;          // an error reply instead of every Nth N/C reply
        long faultsFromRequest = 1;        // the counted faults start at this N/C request
        long garbageOnlyAfterMilliseconds = -1;  // from then on random bytes instead of replies (-1 = never)
        long stallAfterMilliseconds = -1;  // start of the stall (-1 = none)
        long stallMilliseconds = 0;
        long exitAfterMilliseconds = -1;   // -1 = run until SIGTERM / SIGINT
        std::uint64_t seed = 1;            // for the random bytes
    };

    // The error code of an error reply the emulator sends (an assumption,
    // like the error flag: docs/serial-protocol.md).
    static constexpr std::uint8_t injectedErrorCode = 0x02;
    static constexpr std::uint8_t unknownCommandErrorCode = 0x01;
    // The master firmware version the handshake reports.
    static constexpr std::uint8_t firmwareMajor = 3, firmwareMinor = 1;

    // Parses the command line; on error or --help returns false with the
    // message (or usage) in `message`.
    static bool parseArguments(int argc, char** argv, Options& options, std::string& message, bool& helpRequested);
    static std::string usage();

    explicit KatanaEmulator(const Options& options);
    // Runs until the exit time or a termination signal; returns the exit
    // status (0 = normal end).
    int run();

private:
    Options options_;
};
