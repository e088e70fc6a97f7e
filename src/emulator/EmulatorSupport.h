#pragma once

#include <time.h>

#include <cstdint>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

// What every device emulator (fgcontrol-pendulum-emulator,
// fgcontrol-katana-emulator) needs besides its device: the pseudo-terminal
// a client opens like a serial port, clean ends on SIGTERM / SIGINT, a
// monotonic clock, and a command line of "--option value" pairs.
namespace EmulatorSupport {

/// @name Ending
/// @{
// Makes SIGTERM and SIGINT request the end (terminationRequested) and
// ignores SIGPIPE (a client that goes away must not kill the device).
void installTerminationHandlers();
bool terminationRequested();
/// @}

/// @name The monotonic clock
/// @{
timespec now();
timespec addNanoseconds(timespec t, long nanoseconds);
long millisecondsBetween(const timespec& from, const timespec& to);
// Sleeps until `due` (absolute, monotonic); returns early, false, when the
// end is requested meanwhile.
bool sleepUntil(const timespec& due);
/// @}

// The master side of a pseudo-terminal whose slave a client opens as its
// serial device. The emulator holds the slave open itself: that keeps the
// master writable while no client is connected (a master without any slave
// returns EIO) and lets it make the line raw before the first client
// arrives (in the default cooked mode the bytes would be echoed and
// mangled). A link to the slave, when asked for, is removed again when the
// object goes; only a link this object created, never a file in the way.
class PseudoTerminal {
public:
    PseudoTerminal() = default;
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal&) = delete;
    PseudoTerminal& operator=(const PseudoTerminal&) = delete;

    // Creates it (the master non-blocking) and the link `linkPath` when
    // not empty. Returns false with one line in `error`.
    bool open(const std::string& linkPath, std::string& error);
    int master() const { return master_; }
    const std::string& slavePath() const { return slavePath_; }

private:
    int master_ = -1;
    int slaveHolder_ = -1;
    std::string slavePath_;
    std::string linkPath_;  // the link this object created
};

/// @name The command line
/// @{
// Sets a field from an option's value; false when the value is not valid.
using OptionSetter = std::function<bool(const char* value)>;
OptionSetter textOption(std::string& field);
// A whole number >= minimum.
OptionSetter numberOption(long& field, long minimum = 0);
OptionSetter numberOption(std::uint64_t& field);
OptionSetter numberOption(double& field);

// Parses "--option value" pairs into `options`. On error or --help / -h
// returns false with the message (or `usage`) in `message`.
bool parseOptions(int argc, char** argv, const std::vector<std::pair<std::string, OptionSetter>>& options,
                  const std::string& usage, std::string& message, bool& helpRequested);

// The whole main() of an emulator program: parses the command line (the
// usage on stdout for --help, exit 0; the problem on stderr, exit 2) and
// runs the emulator.
template <class Emulator>
int emulatorMain(int argc, char** argv) {
    typename Emulator::Options options;
    std::string message;
    bool help = false;
    if (!Emulator::parseArguments(argc, argv, options, message, help)) {
        (help ? std::cout : std::cerr) << message;
        return help ? 0 : 2;
    }
    return Emulator(options).run();
}
/// @}

}  // namespace EmulatorSupport

