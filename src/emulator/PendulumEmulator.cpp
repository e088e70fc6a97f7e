#include "emulator/PendulumEmulator.h"

#include "datasources/pendulum/PendulumFrameDecoder.h"
#include "datasources/pendulum/PendulumProtocol.h"
#include "datasources/pendulum/PotentiometerAngleDecoder.h"
#include "datasources/pendulum/SimulatedPendulum.h"
#include "framework/FWError.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <random>
#include <vector>

namespace {
volatile sig_atomic_t terminationRequested = 0;

void requestTermination(int) { terminationRequested = 1; }

bool parseLong(const char* text, long minimum, long& out) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || value < minimum) return false;
    out = value;
    return true;
}

bool parseDouble(const char* text, double& out) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text, &end);
    if (errno != 0 || end == text || *end != '\0') return false;
    out = value;
    return true;
}

timespec addNanoseconds(timespec t, long nanoseconds) {
    t.tv_nsec += nanoseconds;
    while (t.tv_nsec >= 1000000000L) {
        t.tv_nsec -= 1000000000L;
        ++t.tv_sec;
    }
    return t;
}

long millisecondsBetween(const timespec& from, const timespec& to) {
    return (to.tv_sec - from.tv_sec) * 1000L + (to.tv_nsec - from.tv_nsec) / 1000000L;
}

// Removes the link it created when the emulator ends, whichever way.
class LinkGuard {
public:
    explicit LinkGuard(std::string path) : path_(std::move(path)) {}
    ~LinkGuard() {
        if (!path_.empty()) ::unlink(path_.c_str());
    }
    LinkGuard(const LinkGuard&) = delete;
    LinkGuard& operator=(const LinkGuard&) = delete;

private:
    std::string path_;
};
}  // namespace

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
    helpRequested = false;
    for (int i = 1; i < argc; ++i) {
        const std::string option = argv[i];
        if (option == "--help" || option == "-h") {
            helpRequested = true;
            message = usage();
            return false;
        }
        if (i + 1 >= argc) {
            message = "option " + option + " needs a value (or is unknown)\n" + usage();
            return false;
        }
        const char* value = argv[++i];
        bool ok = true;
        long seed = 0;
        if (option == "--link")
            options.linkPath = value;
        else if (option == "--garbage-every")
            ok = parseLong(value, 0, options.garbageEvery);
        else if (option == "--garbage-after-ms")
            ok = parseLong(value, 0, options.garbageOnlyAfterMilliseconds);
        else if (option == "--stall-after-ms")
            ok = parseLong(value, 0, options.stallAfterMilliseconds);
        else if (option == "--stall-ms")
            ok = parseLong(value, 0, options.stallMilliseconds);
        else if (option == "--exit-after-ms")
            ok = parseLong(value, 0, options.exitAfterMilliseconds);
        else if (option == "--initial-angle")
            ok = parseDouble(value, options.initialAngleDegrees);
        else if (option == "--seed") {
            ok = parseLong(value, 0, seed);
            options.seed = static_cast<std::uint64_t>(seed);
        } else {
            message = "unknown option " + option + "\n" + usage();
            return false;
        }
        if (!ok) {
            message = "option " + option + ": '" + value + "' is not a valid number\n";
            return false;
        }
    }
    return true;
}

PendulumEmulator::PendulumEmulator(const Options& options) : options_(options) {}

int PendulumEmulator::run() {
    struct sigaction action{};
    action.sa_handler = requestTermination;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGTERM, &action, nullptr);
    ::sigaction(SIGINT, &action, nullptr);
    ::signal(SIGPIPE, SIG_IGN);

    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        std::cerr << "fgcontrol-pendulum-emulator: cannot create a pseudo-terminal: " << std::strerror(errno) << "\n";
        return 1;
    }
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    const char* slaveName = ::ptsname(master);
    if (!slaveName) {
        std::cerr << "fgcontrol-pendulum-emulator: ptsname failed: " << std::strerror(errno) << "\n";
        ::close(master);
        return 1;
    }
    const std::string slavePath = slaveName;
    // Holding the slave open ourselves keeps the master writable while no
    // client is connected (a master without any slave returns EIO), and lets
    // us make the line raw before the first client arrives: with the default
    // cooked mode the frames would be echoed and mangled.
    const int slaveHolder = ::open(slavePath.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slaveHolder >= 0) {
        termios raw{};
        if (::tcgetattr(slaveHolder, &raw) == 0) {
            ::cfmakeraw(&raw);
            ::tcsetattr(slaveHolder, TCSANOW, &raw);
        }
    }

    if (!options_.linkPath.empty()) {
        struct stat existing{};
        if (::lstat(options_.linkPath.c_str(), &existing) == 0 && S_ISLNK(existing.st_mode))
            ::unlink(options_.linkPath.c_str());
        if (::symlink(slavePath.c_str(), options_.linkPath.c_str()) != 0) {
            std::cerr << "fgcontrol-pendulum-emulator: cannot create link " << options_.linkPath << ": "
                      << std::strerror(errno) << "\n";
            if (slaveHolder >= 0) ::close(slaveHolder);
            ::close(master);
            return 1;
        }
    }
    // Only a link this program created is removed at the end (never a file
    // that was in the way).
    LinkGuard link(options_.linkPath);
    std::cout << slavePath << std::endl;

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

        timespec start{};
        ::clock_gettime(CLOCK_MONOTONIC, &start);
        timespec due = start;
        long frame = 0;
        while (!terminationRequested) {
            due = addNanoseconds(due, frameNanoseconds);
            while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &due, nullptr) == EINTR)
                if (terminationRequested) break;
            if (terminationRequested) break;
            timespec now{};
            ::clock_gettime(CLOCK_MONOTONIC, &now);
            // Far behind (the machine was busy): skip ahead rather than
            // replaying the backlog at full speed.
            if (millisecondsBetween(due, now) > 200) due = now;
            const long elapsed = millisecondsBetween(start, now);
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
    if (slaveHolder >= 0) ::close(slaveHolder);
    ::close(master);
    return status;
}
